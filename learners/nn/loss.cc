#include "learners/nn/loss.h"

#include <cmath>

namespace planbench::learners::nn {

std::string LossOptions::Validate() const {
  if (kind == Kind::kHuber && !(delta > 0 && std::isfinite(delta))) {
    return "huber_delta must be > 0";
  }
  return "";
}

const char* ToString(LossOptions::Kind kind) {
  return kind == LossOptions::Kind::kMse ? "mse" : "huber";
}

}  // namespace planbench::learners::nn
