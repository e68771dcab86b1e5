# Results of a run: CSV, JSON, JUnit XML, off-screen (OSMesa) rendered plots and frames, HTML.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
# Three parts, headers mirroring the sources (include/mrtsltp/report/<part>/, src/<part>/):
#   render  the OSMesa context, mjvFigure plots, frames, images, PNG
#   files   the run files: summary.json, trajectory.csv, input.csv, drives.csv, junit.xml, and
#           their readers
#   page    the HTML page and the run's report assembled from the files
file(GLOB MRTSLTP_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
mrtsltp_library(report ${MRTSLTP_REPORT_SOURCES})
target_include_directories(mrtsltp_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mrtsltp_report PUBLIC mrtsltp::sim PkgConfig::OSMESA PNG::PNG
                      PRIVATE nlohmann_json::nlohmann_json)
