# attache_ui_qt: the operator application's widgets. The only target that sees Qt; the renderer
# core (attache_ui) stays Qt-free so the CLI and the screenshot tests need no display.
find_package(Qt5 5.12 COMPONENTS Widgets Concurrent QUIET)
if(NOT Qt5Widgets_FOUND)
  message(STATUS "Qt5 Widgets not found: the operator application (attache) is not built")
  return()
endif()

set(CMAKE_AUTOMOC ON)
attache_library(attache_ui_qt
  SOURCES distance_worker.cpp
          goal_panel.cpp
          joint_panel.cpp
          main_window.cpp
          main_window_menus.cpp
          plan_panel.cpp
          plan_worker.cpp
          planning_dialog.cpp
          recent_scenes.cpp
          scene_view.cpp
  PUBLIC_DEPS attache_ui Qt5::Widgets
  PRIVATE_DEPS Qt5::Concurrent Threads::Threads)
