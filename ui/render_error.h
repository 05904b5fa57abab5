#pragma once
// Failures of the graphics stack (no GL context, missing entry points, shader errors).
// Not user input: the user can only fix them by installing a working OpenGL/OSMesa.

#include <string>

#include "core/error.h"

namespace attache::ui {

class RenderError : public Error {
 public:
  explicit RenderError(const std::string& message)
      : Error(ExitCode::Internal, "render: " + message) {}
};

}  // namespace attache::ui
