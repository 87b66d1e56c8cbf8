find_package(benchmark REQUIRED)

# One folder per layer benchmarked; every one is required.
add_subdirectory(controller)
add_subdirectory(dds)
add_subdirectory(fleet)
add_subdirectory(network)
add_subdirectory(sim)
add_subdirectory(vision)
add_subdirectory(xcs)
