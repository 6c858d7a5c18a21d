add_library(phosphor_bench_scenes STATIC bench_scenes.cpp)
target_include_directories(phosphor_bench_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(phosphor_bench_scenes PRIVATE PHOSPHOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(phosphor_bench_scenes PUBLIC phosphor::shade)
phosphor_target_defaults(phosphor_bench_scenes)

add_executable(shade_bench shade_bench.cpp)
target_link_libraries(shade_bench PRIVATE phosphor_bench_scenes benchmark::benchmark)
phosphor_target_defaults(shade_bench)

# The Mesa llvmpipe peer (EGL surfaceless + GLSL). Its packages are in bench/shade/packages.txt,
# installed by bench/shade/run.sh, not by scripts/install-deps.sh.
find_library(PHOSPHOR_EGL_LIB EGL)
find_library(PHOSPHOR_OPENGL_LIB OpenGL)
if(PHOSPHOR_EGL_LIB AND PHOSPHOR_OPENGL_LIB)
  add_executable(shade_llvmpipe_peer llvmpipe_peer.cpp)
  target_link_libraries(shade_llvmpipe_peer PRIVATE phosphor_bench_scenes phosphor::io ${PHOSPHOR_EGL_LIB} ${PHOSPHOR_OPENGL_LIB})
  phosphor_target_defaults(shade_llvmpipe_peer)
else()
  message(STATUS "bench: libEGL/libOpenGL not found; shade_llvmpipe_peer not built (bash bench/shade/run.sh installs them)")
endif()

add_executable(shade_scene_to_pfm scene_to_pfm.cpp)
target_link_libraries(shade_scene_to_pfm PRIVATE phosphor::shade)
target_include_directories(shade_scene_to_pfm PRIVATE ${PROJECT_SOURCE_DIR})
phosphor_target_defaults(shade_scene_to_pfm)

add_executable(shade_stage_times stage_times.cpp)
target_link_libraries(shade_stage_times PRIVATE phosphor_bench_scenes)
phosphor_target_defaults(shade_stage_times)
