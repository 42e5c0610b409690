# The viewer: GLFW window or OSMesa offscreen context, ImGui panels, the render worker.
# GL is never linked: ui/gl.h loads the entry points from the context at run time (GLFW
# loads libGL.so.1 for a window, ui/offscreen_context.cpp dlopens libOSMesa.so.8), so one
# executable serves both without libGL and libOSMesa meeting in one process.
find_package(glfw3 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_path(TCVOL_OSMESA_INCLUDE GL/osmesa.h REQUIRED)
set(TCVOL_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
    "ImGui backend sources (Debian's libimgui-dev ships them among its examples)")
if(NOT EXISTS ${TCVOL_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
  message(FATAL_ERROR "imgui_impl_opengl3.cpp not found in TCVOL_IMGUI_BACKENDS=${TCVOL_IMGUI_BACKENDS}")
endif()

# Third-party glue as its own library: the OpenGL3 backend with our loader (libimgui.a's
# copy loads libGL.so.1 itself and fails under OSMesa) and the GLFW backend.
add_library(tcvol_imgui_backends OBJECT
  ${TCVOL_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp
  ${TCVOL_IMGUI_BACKENDS}/imgui_impl_glfw.cpp)
target_compile_definitions(tcvol_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM GLFW_INCLUDE_NONE)
target_include_directories(tcvol_imgui_backends PRIVATE ${CMAKE_SOURCE_DIR} /usr/include/imgui/backends)
set_source_files_properties(${TCVOL_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp PROPERTIES
  COMPILE_OPTIONS "-include;${CMAKE_CURRENT_SOURCE_DIR}/gl.h")
target_link_libraries(tcvol_imgui_backends PRIVATE PkgConfig::IMGUI glfw)
if(TCVOL_SANITIZE)
  target_compile_options(tcvol_imgui_backends PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
endif()

add_library(tcvol_ui STATIC
  budget_panel.cpp
  clip_panel.cpp
  data_panel.cpp
  file_browser.cpp
  gl.cpp
  help_panel.cpp
  offscreen_context.cpp
  overlays.cpp
  script_player.cpp
  tf_editor.cpp
  tracker_panel.cpp
  view_input.cpp
  view_panel.cpp
  view_texture.cpp
  viewer.cpp
  viewer_app.cpp
  widget_rects.cpp
  $<TARGET_OBJECTS:tcvol_imgui_backends>)
tcvol_layer_headers(tcvol_ui ui)
# File by file: ui/gl.h renames the GL entry points with macros that clash with <GL/gl.h> in
# another file of the same batch.
set_target_properties(tcvol_ui tcvol_imgui_backends PROPERTIES UNITY_BUILD OFF)
target_include_directories(tcvol_ui PRIVATE /usr/include/imgui/backends ${TCVOL_OSMESA_INCLUDE})
target_link_libraries(tcvol_ui PUBLIC tcvol_view PRIVATE glfw PkgConfig::IMGUI Threads::Threads ${CMAKE_DL_LIBS})
