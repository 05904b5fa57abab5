#pragma once
// Sanitized builds only: keeps the GL driver Mesa's GLX loaded for this process mapped until exit.

#include <dlfcn.h>
#include <link.h>

#include <string>
#include <vector>

namespace attache::ui {

/// GLX unloads its DRI driver (swrast_dri.so under Xvfb) while QApplication shuts down, before
/// LeakSanitizer's exit-time check, and two 56-byte blocks that only the driver's globals point
/// to then look leaked ("<unknown module>"): with the driver kept mapped the report is gone, and
/// keeping any other unloaded library mapped instead changes nothing (LD_PRELOAD'ed dlclose
/// filter, 2026-12-17; docs/robustness.md). Call after the event loop, before QApplication is
/// destroyed; does nothing when no driver is loaded. Not needed outside the sanitizers.
inline void keep_gl_driver_loaded() {
  std::vector<std::string> drivers;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* out) {
        const std::string name = info->dlpi_name != nullptr ? info->dlpi_name : "";
        if (name.find("_dri.so") != std::string::npos)
          static_cast<std::vector<std::string>*>(out)->push_back(name);
        return 0;
      },
      &drivers);
  // RTLD_NOLOAD: only a driver that is loaded already; the handle is never closed on purpose.
  for (const std::string& d : drivers) dlopen(d.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
}

}  // namespace attache::ui
