#include "sim/urdf_checks.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sim/model_error.hpp"

namespace gaitsweep::sim::detail {
namespace {

// The numbers of an attribute ("0 0.1 -0.2"): each must parse whole and be finite.
std::vector<double> numbers(const TiXmlElement& e, const char* attribute, const std::string& where) {
  const char* text = e.Attribute(attribute);
  std::vector<double> out;
  if (!text) return out;
  std::istringstream words(text);
  std::string w;
  while (words >> w) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end != w.c_str() + w.size() || errno == ERANGE || !std::isfinite(v))
      throw ModelError("model: " + where + " " + e.ValueStr() + " " + attribute + " = \"" + text +
                       "\" is not a list of finite numbers");
    out.push_back(v);
  }
  return out;
}

double number(const TiXmlElement& e, const char* attribute, const std::string& where) {
  const std::vector<double> v = numbers(e, attribute, where);
  if (v.size() != 1)
    throw ModelError("model: " + where + " " + e.ValueStr() + " needs one number in " + attribute);
  return v[0];
}

void check_origin(const TiXmlElement& parent, const std::string& where) {
  if (const TiXmlElement* o = parent.FirstChildElement("origin")) {
    for (const char* a : {"xyz", "rpy"})
      if (o->Attribute(a) && numbers(*o, a, where).size() != 3)
        throw ModelError("model: " + where + " origin " + a + " needs three numbers");
  }
}

// The byte offset of the first byte that is no part of well-formed UTF-8 (a NUL counts), or npos. TinyXML
// steps over a multi-byte sequence by its lead byte alone, so a sequence cut short at the end of the text
// reads past it (a fuzzer's find).
std::size_t first_bad_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = lead == 0             ? 0
                               : lead < 0x80         ? 1
                               : (lead >> 5) == 0x6  ? 2
                               : (lead >> 4) == 0xE  ? 3
                               : (lead >> 3) == 0x1E ? 4
                                                     : 0;
    if (length == 0 || i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k)
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 0x2) return i;
    i += length;
  }
  return std::string_view::npos;
}

}  // namespace

void check_urdf_values(std::string_view urdf_xml) {
  if (const std::size_t at = first_bad_utf8(urdf_xml); at != std::string_view::npos) {
    const auto line =
        1 + std::count(urdf_xml.begin(), urdf_xml.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    throw ModelError("model: the URDF is not UTF-8 text: byte " + std::to_string(at) + " (line " +
                     std::to_string(line) + ") is " +
                     (urdf_xml[at] == 0 ? std::string("a NUL") : "no part of a UTF-8 character"));
  }
  TiXmlDocument doc;
  doc.Parse(std::string(urdf_xml).c_str());
  if (doc.Error())
    throw ModelError(std::string("model: the URDF is not well-formed XML: ") + doc.ErrorDesc() + " (line " +
                     std::to_string(doc.ErrorRow()) + ")");
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw ModelError("model: the URDF has no <robot> element");
  std::set<std::string> links;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const char* name = l->Attribute("name");
    if (!name) throw ModelError("model: a <link> has no name");
    const std::string where = "link '" + std::string(name) + "'";
    if (!links.insert(name).second) throw ModelError("model: " + where + " is defined twice");
    if (const TiXmlElement* in = l->FirstChildElement("inertial")) {
      check_origin(*in, where + " inertial");
      if (const TiXmlElement* m = in->FirstChildElement("mass")) {
        const double mass = number(*m, "value", where);
        if (!(mass > 0))
          throw ModelError("model: " + where + " has mass " + m->Attribute("value") +
                           "; expected a positive finite mass [kg]");
      }
      if (const TiXmlElement* I = in->FirstChildElement("inertia")) {
        double d[3] = {0, 0, 0};
        const char* diagonal[3] = {"ixx", "iyy", "izz"};
        for (int k = 0; k < 3; ++k) {
          d[k] = number(*I, diagonal[k], where);
          if (d[k] < 0)
            throw ModelError("model: " + where + " inertia " + diagonal[k] + " = " +
                             I->Attribute(diagonal[k]) +
                             " is negative; expected a non-negative moment of inertia [kg m^2]");
        }
        for (const char* off : {"ixy", "ixz", "iyz"})
          if (I->Attribute(off)) (void)number(*I, off, where);
        if (d[0] + d[1] < d[2] * (1 - 1e-9) || d[0] + d[2] < d[1] * (1 - 1e-9) ||
            d[1] + d[2] < d[0] * (1 - 1e-9))
          throw ModelError("model: " + where +
                           " inertia violates the triangle inequality (ixx + iyy >= izz, ...)");
      }
    }
    for (const TiXmlElement* c = l->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
      check_origin(*c, where + " collision");
      const TiXmlElement* g = c->FirstChildElement("geometry");
      for (const TiXmlElement* s = g ? g->FirstChildElement() : nullptr; s; s = s->NextSiblingElement())
        for (const char* a : {"size", "radius", "length"})
          for (double v : numbers(*s, a, where + " collision"))
            if (!(v > 0))
              throw ModelError("model: " + where + " collision " + s->ValueStr() + " " + a + " must be > 0");
    }
  }
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  std::map<std::string, std::string> joint_of;   // child link -> the joint naming it
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string where =
        "joint '" + std::string(j->Attribute("name") ? j->Attribute("name") : "?") + "'";
    check_origin(*j, where);
    std::string ends[2];
    for (int k = 0; k < 2; ++k) {
      const char* end = k == 0 ? "parent" : "child";
      const TiXmlElement* e = j->FirstChildElement(end);
      const char* link = e ? e->Attribute("link") : nullptr;
      if (!link) throw ModelError("model: " + where + " has no <" + end + " link=...>");
      if (!links.count(link))
        throw ModelError("model: " + where + " names " + end + " link '" + link + "', which is not defined");
      ends[k] = link;
    }
    if (ends[0] == ends[1])
      throw ModelError("model: " + where + " joins link '" + ends[0] +
                       "' to itself; expected a tree of links");
    if (!parent_of.emplace(ends[1], ends[0]).second)
      throw ModelError("model: " + where + " gives link '" + ends[1] + "' a second parent (" +
                       joint_of[ends[1]] + " gives it one); expected a tree of links");
    joint_of.emplace(ends[1], where);
    if (const TiXmlElement* axis = j->FirstChildElement("axis"))
      if (numbers(*axis, "xyz", where).size() != 3)
        throw ModelError("model: " + where + " axis needs three numbers");
    if (const TiXmlElement* limit = j->FirstChildElement("limit"))
      for (const char* a : {"lower", "upper", "effort", "velocity"})
        if (limit->Attribute(a)) (void)number(*limit, a, where + " limit");
  }
  // A loop of joints (a -> b -> a) is no tree; urdfdom would also keep its links alive for ever.
  for (const auto& [child, first_parent] : parent_of) {
    std::string up = first_parent;
    for (std::size_t steps = 0; parent_of.count(up); up = parent_of.at(up))
      if (up == child || ++steps > parent_of.size())
        throw ModelError("model: " + joint_of.at(child) + " closes a loop through link '" + child +
                         "'; expected a tree of links");
  }
}

}  // namespace gaitsweep::sim::detail
