#include "gaits/field.hpp"

#include <sstream>

namespace gaitsweep::gaits {

std::string out_of_range_value(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string accepted_text(FieldKind kind, std::string_view key, double min, double max, std::string_view unit,
                          const std::vector<std::string_view>& choices) {
  switch (kind) {
    case FieldKind::text:
      return "a string";
    case FieldKind::object:
      return "an object";
    case FieldKind::choice: {
      std::string s;
      for (std::string_view c : choices) s.append(s.empty() ? "" : " | ").append(c);
      return s;
    }
    case FieldKind::real:
    case FieldKind::whole: {
      std::ostringstream s;
      s << min << " <= " << key << " <= " << max;
      if (!unit.empty() && unit != "-") s << " [" << unit << "]";
      if (kind == FieldKind::whole) s << ", a whole number";
      return s.str();
    }
    case FieldKind::count:
      return "a whole number from 0 to 18446744073709551615";
    case FieldKind::flag:
      return "true | false";
  }
  return "";
}

std::string out_of_range_message(std::string_view owner, FieldKind kind, std::string_view key, double value,
                                 double min, double max, std::string_view unit) {
  std::ostringstream s;
  if (!owner.empty()) s << owner << ": ";
  s << key << " = " << value << " is out of range; expected " << accepted_text(kind, key, min, max, unit, {});
  return s.str();
}

}  // namespace gaitsweep::gaits
