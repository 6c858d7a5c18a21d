# quantize_bench: every registered method at 512² and 4096², plus the packed-bits fast
# path and the wavefront threads. quality_table: the error figures on a set of images.
add_executable(quantize_bench quantize_bench.cpp)
target_link_libraries(quantize_bench PRIVATE phosphor::quantize benchmark::benchmark)
target_include_directories(quantize_bench PRIVATE ${PROJECT_SOURCE_DIR})
phosphor_target_defaults(quantize_bench)

add_executable(quality_table quality_table.cpp)
target_link_libraries(quality_table PRIVATE phosphor::quantize phosphor::metrics phosphor::io)
target_include_directories(quality_table PRIVATE ${PROJECT_SOURCE_DIR})
phosphor_target_defaults(quality_table)

# quantize_peer: the phosphor side of peers.sh (input frame, timing, scoring).
add_executable(quantize_peer quantize_peer.cpp)
target_link_libraries(quantize_peer PRIVATE phosphor::quantize phosphor::metrics phosphor::io)
target_include_directories(quantize_peer PRIVATE ${PROJECT_SOURCE_DIR})
phosphor_target_defaults(quantize_peer)
