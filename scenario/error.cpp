#include "scenario/error.h"

namespace polywall {

int exit_code(const std::exception& e) {
  const auto* error = dynamic_cast<const Error*>(&e);
  return error && error->kind() == ErrorKind::input ? kExitInput : kExitRuntime;
}

}  // namespace polywall
