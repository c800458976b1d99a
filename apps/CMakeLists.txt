add_subdirectory(hovcov-sim)
