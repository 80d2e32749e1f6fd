# The Aqua vehicle layer (namespace aqua): parameters, body and paddle models, reverse model,
# simulator. Depends on the periodic layer only (errors, YAML reading, atomic output).
add_library(floquet_vehicle
  src/params.cpp
  src/body.cpp
  src/paddle.cpp
  src/thrust_law.cpp
  src/single_paddle.cpp
  src/gait.cpp
  src/vehicle_dynamics.cpp
  src/simulator.cpp
  src/allocation.cpp
  src/validation.cpp
)
add_library(floquet::vehicle ALIAS floquet_vehicle)
target_include_directories(floquet_vehicle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The periodic layer's internal YAML reader is shared so that both file formats report errors the
# same way (file:line: key path: reason).
target_include_directories(floquet_vehicle PRIVATE ${PROJECT_SOURCE_DIR}/periodic/src)
target_link_libraries(floquet_vehicle
  PUBLIC floquet::periodic Eigen3::Eigen
  PRIVATE floquet_warnings yaml-cpp Boost::headers)
