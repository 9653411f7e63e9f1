# ob_records: the typed results of runs and their file formats — the run folder (file names, run
# id, image geometry, trajectory/plan CSVs). Written by the runner, read by the report.
ob_add_library(ob_records
  SOURCES run_folder.cpp
  PUBLIC_LIBS ob_common
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
