# The Aqua vehicle layer (namespace aqua). Filled in by the vehicle issue; for now an interface
# target so that the layering (vehicle -> periodic -> linalg) is in place.
add_library(floquet_vehicle INTERFACE)
add_library(floquet::vehicle ALIAS floquet_vehicle)
target_include_directories(floquet_vehicle INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(floquet_vehicle INTERFACE floquet::periodic)
