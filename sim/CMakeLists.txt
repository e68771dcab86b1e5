# The simulated hardware of the paper's section 5, in three targets so that a program can link the
# parts it needs without MuJoCo:
#   mrtsltp::ethercat  emulated EtherCAT CiA 402 drives, bus and master (src/ethercat): C++ only
#   mrtsltp::scenario  the YAML scenario format and its loader (src/scenario): yaml-cpp, the robot,
#                      the drives' parameters; no MuJoCo, so `mrtsltp check` runs without it
#   mrtsltp::sim       the MuJoCo robot and its axes (src/plant), the controller and the simulation
#                      loop (src/control), the run's figures (src/metrics): MuJoCo 2.2
# Headers mirror the sources: include/mrtsltp/sim/<part>/x.hpp, src/<part>/x.cpp.
file(GLOB MRTSLTP_ETHERCAT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/ethercat/*.cpp)
mrtsltp_library(ethercat ${MRTSLTP_ETHERCAT_SOURCES})

find_package(yaml-cpp REQUIRED)  # scenario files (src/scenario/yaml.cpp)
file(GLOB MRTSLTP_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/scenario/*.cpp)
mrtsltp_library(scenario ${MRTSLTP_SCENARIO_SOURCES})
target_link_libraries(mrtsltp_scenario PUBLIC mrtsltp::ethercat mrtsltp::robot mrtsltp::io mrtsltp::planner
                      PRIVATE yaml-cpp)
# The robot model a scenario outside the repository gets by default.
target_compile_definitions(mrtsltp_scenario PUBLIC MRTSLTP_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
# Its bytes, compiled in (src/scenario/bundled_model.cpp): the light `check` recognises it without
# MuJoCo. Re-configured when the model changes.
set(MRTSLTP_BUNDLED_MODEL ${PROJECT_SOURCE_DIR}/models/robot6.xml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MRTSLTP_BUNDLED_MODEL})
file(READ ${MRTSLTP_BUNDLED_MODEL} MRTSLTP_BUNDLED_MODEL_TEXT)
configure_file(src/scenario/bundled_model_text.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/bundled_model_text.hpp @ONLY)
target_include_directories(mrtsltp_scenario PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# Debian's mujocoTargets.cmake names /usr/include/libqhull_r as an include directory; libqhull-dev
# provides it (scripts/install-deps.sh installs it), see docs/mujoco-osmesa.md.
find_package(mujoco REQUIRED)
file(GLOB MRTSLTP_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/plant/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/control/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/metrics/*.cpp)
mrtsltp_library(sim ${MRTSLTP_SIM_SOURCES})
target_link_libraries(mrtsltp_sim PUBLIC mrtsltp::scenario mrtsltp::ethercat mrtsltp::robot mrtsltp::io
                      mrtsltp::planner mujoco::mujoco)
