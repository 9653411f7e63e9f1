# ob_report: results in, documents out — paired statistics, the report, compare and check, and
# their figures. Reads result folders (ob_records); links no simulator, costmap, planner,
# navigation or runner. OpenCV's headers are included only by the two figure translation units.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

ob_add_library(ob_report
  SOURCES
    stats.cpp analysis.cpp result_set.cpp artefacts.cpp
    document.cpp format.cpp report.cpp compare.cpp check.cpp
    plot.cpp figures.cpp
  PUBLIC_LIBS ob_records ob_common
  PRIVATE_LIBS ob_msgs nlohmann_json::nlohmann_json ${OpenCV_LIBS})  # ob_msgs: the PNG codecs (msgs/image_codecs_cv.hpp)
set_source_files_properties(plot.cpp figures.cpp PROPERTIES INCLUDE_DIRECTORIES "${OpenCV_INCLUDE_DIRS}")
