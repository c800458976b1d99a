# SPDX-License-Identifier: GPL-3.0-or-later
# hovcov-sim: the command-line front end (the README's "Command line"). main.cpp parses and maps
# failures to exit statuses; each subcommand lives in its own file.
add_executable(hovcov-sim main.cpp partition.cpp evaluate.cpp run.cpp run_directory.cpp progress.cpp
  scenario_args.cpp sweep.cpp figure_options.cpp animate.cpp)
target_link_libraries(hovcov-sim PRIVATE hovcov_render hovcov_io hovcov_core CLI11::CLI11 TBB::tbb hovcov_allocator hovcov_warnings)
set_target_properties(hovcov-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
