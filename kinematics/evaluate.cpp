#include "kinematics/evaluate.hpp"

namespace kinviz {

Data::Data(const Model& model)
    : q(model.coordinates.size()), nodes(model.nodes.size()), base_cache(model.bases.size()) {}

void evaluate(const Model& model, Data& data, double t) {
  data.time = t;
  if (!model.loops.empty()) {
    closeLoops(model, data, t);  // leaves every coordinate at time t
  } else {
    evaluateCoordinates(model, data, t);
  }
  forwardKinematics(model, data);
}

}  // namespace kinviz
