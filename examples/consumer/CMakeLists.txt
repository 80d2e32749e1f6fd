# A program outside the floquet source tree, built against an installed floquet:
#   cmake -S examples/consumer -B consumer-build -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build consumer-build && consumer-build/model_exponents MODEL.yaml
# scripts/check_install.sh does exactly this against a temporary prefix.
cmake_minimum_required(VERSION 3.22)
project(floquet_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(floquet 0.1 REQUIRED)

add_executable(model_exponents model_exponents.cpp)
target_link_libraries(model_exponents PRIVATE floquet::periodic)

# floquet::vehicle too, so that the install's third target is known to link.
add_executable(vehicle_mass vehicle_mass.cpp)
target_link_libraries(vehicle_mass PRIVATE floquet::vehicle)
