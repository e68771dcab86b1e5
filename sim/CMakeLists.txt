# The simulated hardware of the paper's section 5: EtherCAT CiA 402 drives, the controller and the
# MuJoCo robot. Depends on the planner and MuJoCo 2.2.
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)  # scenario files (src/scenario_yaml.cpp)
# Debian's mujocoTargets.cmake names /usr/include/libqhull_r as an include directory; libqhull-dev
# provides it (scripts/install-deps.sh installs it), see shared/NOTES-mujoco-osmesa.md.
file(GLOB MRTSLTP_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mrtsltp_sim STATIC ${MRTSLTP_SIM_SOURCES})
add_library(mrtsltp::sim ALIAS mrtsltp_sim)
target_include_directories(mrtsltp_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrtsltp_sim PUBLIC mrtsltp::planner mrtsltp::robot mrtsltp::io mujoco::mujoco)
target_link_libraries(mrtsltp_sim PUBLIC yaml-cpp)
target_compile_definitions(mrtsltp_sim PUBLIC MRTSLTP_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
