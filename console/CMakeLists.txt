# The terminal operator console: view-model, engine clients (DDS and in-process twin), the
# ncurses view (one library), and the superion-console executable (app/).
set(CURSES_NEED_WIDE TRUE)
find_package(Curses REQUIRED)

add_library(superion_console STATIC
  src/command_line.cpp
  src/batch_session.cpp
  src/console_view.cpp
  src/curses_text.cpp
  src/dds_engine_client.cpp
  src/in_process_client.cpp
  src/preview_render.cpp
  src/roi_editor.cpp
  src/state_panels.cpp
  src/view_model.cpp)
target_include_directories(superion_console PUBLIC include)
target_include_directories(superion_console SYSTEM PRIVATE ${CURSES_INCLUDE_DIRS})
target_link_libraries(superion_console
  PUBLIC superion::common superion::transport
  PRIVATE superion::warnings ${CURSES_LIBRARIES})
add_library(superion::console ALIAS superion_console)

add_subdirectory(app)
add_subdirectory(snapshot)
