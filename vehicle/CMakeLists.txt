# The Aqua vehicle layer (namespace aqua): parameters, body and paddle models, reverse model,
# simulator. Depends on the periodic layer (errors, atomic output) and, privately, on the internal
# YAML reader floquet::yaml (so that both file formats report errors the same way:
# file:line: key path: reason) and the kernels of floquet::linalg (Gauss–Legendre nodes).
add_library(floquet_vehicle
  src/params.cpp
  src/body.cpp
  src/hull_lift.cpp
  src/paddle.cpp
  src/thrust_law.cpp
  src/single_paddle.cpp
  src/gait.cpp
  src/vehicle_dynamics.cpp
  src/simulator.cpp
  src/allocation.cpp
  src/thrust_map.cpp
  src/paddle_force_map.cpp
  src/validation.cpp
  src/straight_swim.cpp
  src/periodic_vehicle.cpp
  src/vehicle_linearization.cpp
  src/reference_table.cpp
  src/maneuvers.cpp
  src/uturn.cpp src/uturn_guidance.cpp src/uturn_optimizer.cpp
  src/reference_file.cpp
  src/tracking_metrics.cpp
  src/controllers/pid.cpp src/controllers/pid_gains_file.cpp
  src/controllers/model_based.cpp
  src/controllers/miac.cpp src/controllers/miac_tuning.cpp
  src/vehicle_gains.cpp src/controllers/floquet_controller.cpp
  src/closed_loop.cpp
)
add_library(floquet::vehicle ALIAS floquet_vehicle)
floquet_precompile_headers(floquet_vehicle)
target_include_directories(floquet_vehicle PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# POSITION_INDEPENDENT_CODE: the static library also goes into the Python module (a shared object).
set_target_properties(floquet_vehicle PROPERTIES EXPORT_NAME vehicle POSITION_INDEPENDENT_CODE ON)
target_link_libraries(floquet_vehicle
  PUBLIC floquet::periodic Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:floquet_warnings> $<BUILD_INTERFACE:floquet::yaml> floquet::linalg ${FLOQUET_YAML_CPP} Boost::headers Threads::Threads
          Pagmo::pagmo ${FLOQUET_NLOPT_TARGET})
