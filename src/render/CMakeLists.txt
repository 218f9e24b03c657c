# hairlod_render: offscreen OpenGL 3.3 through EGL. Separate from the core so
# nothing else needs GL.
add_library(hairlod_render STATIC bitmap_text.cpp image_error.cpp offscreen_gl.cpp render_scene.cpp scene_renderer.cpp)
target_include_directories(hairlod_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hairlod_render PUBLIC hairlod_core PRIVATE OpenGL::EGL OpenGL::OpenGL hairlod_warnings)
