#include "errors.h"

#include <cstdio>
#include <exception>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"

namespace fingergait::cli {

namespace {
// The machine, not the input nor the program (core/error.h: EnvironmentError).
constexpr int kEnvironmentExit = 5;
}  // namespace

void print_error(const std::string& message) {
  std::fputs(("fingergait: " + escape_control(message) + "\n").c_str(), stderr);
}

int report_errors(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    print_error(e.what());
    return 2;
  } catch (const EnvironmentError& e) {
    print_error(std::string("environment: ") + e.what());
    return kEnvironmentExit;
  } catch (const std::exception& e) {
    print_error(std::string("internal error: ") + e.what());
    return 1;
  }
}

}  // namespace fingergait::cli
