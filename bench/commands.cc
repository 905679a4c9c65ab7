#include "bench/commands.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <new>

#include "method/budget.h"
#include "method/errors.h"

namespace planbench::bench {
namespace {

int g_exit_code = 0;

}  // namespace

CLI::Validator PositiveSeconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool ok =
            !text.empty() && end == text.c_str() + text.size() && std::isfinite(v) && v > 0.0;
        if (!ok) return "must be a number of seconds > 0, not '" + text + "'";
        return v <= method::kMaxTimeLimitS
                   ? ""
                   : "must be at most 1e6 seconds (about 11.6 days; the clock cannot represent "
                     "much longer deadlines), not '" +
                         text + "'";
      },
      "SECONDS>0");
}

int ReportException(const std::string& command) {
  try {
    throw;
  } catch (const method::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const method::SystemError& e) {
    std::cerr << "planbench " << command << ": " << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    std::cerr << "planbench " << command << ": out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "planbench " << command << ": internal error: " << e.what() << "\n";
    return 3;
  } catch (...) {
    std::cerr << "planbench " << command << ": internal error: an unknown exception\n";
    return 3;
  }
}

void RegisterCommands(CLI::App* app) {
  AddListCommand(app);
  AddCheckCommand(app);
  AddPlanCommand(app);
  AddRunCommand(app);
  AddReportCommand(app);
  AddVerifyCommand(app);
  AddMovingAiCommand(app);
  AddMergeCommand(app);
  AddSlurmCommand(app);
  AddCompareCommand(app);
  AddTrainControllerCommand(app);
}

int ExitCode() { return g_exit_code; }

void SetExitCode(int code) { g_exit_code = code; }

}  // namespace planbench::bench
