#include "geometry/method.h"

#include "geometry/errors.h"

namespace planbench::geometry {

TrainingResult Method::Train(const std::vector<const Problem*>& /*problems*/,
                             const Budget& /*budget*/, uint64_t /*seed*/,
                             const std::string& /*save_path*/) {
  throw ConfigError("", 0,
                    name() +
                        " does not train across scenes (train_scenes: needs a method whose "
                        "capabilities include transfers)");
}

}  // namespace planbench::geometry
