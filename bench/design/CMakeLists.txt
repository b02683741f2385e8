# grid_vs_nlopt: the n-variable design search against a dense grid on the FE spine (issue 19: 2 variables
# within the grid step with <= 1/10 of the grid's evaluations; 4 variables within 120). Figures only.
add_executable(grid_vs_nlopt grid_vs_nlopt.cpp)
target_link_libraries(grid_vs_nlopt PRIVATE seatpan_app fmt::fmt)
