# Small programs using the public API exactly as a downstream user would.
add_executable(make_vehicle_model make_vehicle_model.cpp)
target_link_libraries(make_vehicle_model PRIVATE floquet::periodic floquet_warnings)

add_executable(stiff_exponents stiff_exponents.cpp)
target_link_libraries(stiff_exponents PRIVATE floquet::periodic floquet_warnings)
