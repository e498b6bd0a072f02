add_subdirectory(core)
add_subdirectory(stereo)
add_subdirectory(edit)
add_subdirectory(render)
