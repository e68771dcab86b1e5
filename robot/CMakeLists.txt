# The paper's robot (section 4.3, table 1): DH kinematics, task-space paths and their rough
# interpolation into joint positions, the paper's cases. Eigen only.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

file(GLOB MRTSLTP_ROBOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mrtsltp_robot STATIC ${MRTSLTP_ROBOT_SOURCES})
add_library(mrtsltp::robot ALIAS mrtsltp_robot)
target_include_directories(mrtsltp_robot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrtsltp_robot PUBLIC mrtsltp::planner Eigen3::Eigen)
