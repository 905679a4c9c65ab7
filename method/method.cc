#include "method/method.h"

#include "method/errors.h"

namespace planbench::method {

TrainingResult Method::Train(const std::vector<const geometry::Problem*>& /*problems*/,
                             const Budget& /*budget*/, uint64_t /*seed*/,
                             const std::string& /*save_path*/) {
  throw ConfigError("", 0,
                    name() +
                        " does not train across scenes (train_scenes: needs a method whose "
                        "capabilities include transfers)");
}

}  // namespace planbench::method
