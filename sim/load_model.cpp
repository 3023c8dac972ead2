// Loading a model for simulation: parsed, with its self-collision analyses attached
// (A1Model::self_collision).

#include <fstream>
#include <memory>
#include <sstream>

#include "sim/a1_model.hpp"
#include "sim/embedded_self_collision.hpp"
#include "sim/model_error.hpp"
#include "sim/self_collision.hpp"

namespace gaitsweep::sim {
namespace {

// The shipped geometry's analyses, made when gaitsweep was built, when the model has that geometry (the
// embedded model, or a file with the same links, joints and shapes); otherwise its own, made now.
A1Model with_analyses(A1Model model) {
  auto shipped = std::make_shared<const SelfCollisionAnalyses>(detail::embedded_self_collision_analyses());
  if (shipped->find(model) == nullptr) return with_self_collision_analyses(std::move(model));
  model.self_collision = std::move(shipped);
  return model;
}

}  // namespace

A1Model load_a1_model(const std::filesystem::path& urdf_path, InertiaMode mode) {
  std::ifstream in(urdf_path);
  if (!in) throw ModelError("model: cannot open '" + urdf_path.string() + "'");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return with_analyses(parse_a1_model(text.str(), mode));
  } catch (const ModelError& e) {
    throw ModelError(urdf_path.string() + ": " + e.what());
  }
}

A1Model default_a1_model(InertiaMode mode) {
  return with_analyses(parse_a1_model(embedded_a1_urdf(), mode));
}

}  // namespace gaitsweep::sim
