# fluid_step_bench: whole fluid step on the elbow (cell-updates/s, 1 and 2 threads) and triad
# bandwidth. Run: fluid_step_bench [h_m] [steps] [repeat]
add_executable(fluid_step_bench fluid_step_bench.cpp)
target_link_libraries(fluid_step_bench PRIVATE ibdem_fluid ibdem_geometry ibdem_warnings)
