#pragma once
// What urdfdom does not say clearly: a URDF's numbers and references, checked before it parses them. A
// non-finite, negative or garbled mass, inertia, origin or size, or a joint naming a link that does not
// exist, is a ModelError naming the link (or joint), the field and the value. Internal to sim/.

#include <string_view>

namespace gaitsweep::sim::detail {

/// Throws ModelError for the first problem found; returns when the text is well formed as far as it checks.
void check_urdf_values(std::string_view urdf_xml);

}  // namespace gaitsweep::sim::detail
