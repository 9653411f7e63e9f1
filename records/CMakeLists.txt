# ob_records: the typed results of a run (GoalRecord, one per goal) and their file formats: runs.jsonl
# lines, summary.csv rows and the run folder (file names, run id, image geometry, trajectory/plan
# CSVs). Written by the runner, read by the report.
ob_add_library(ob_records
  SOURCES results.cpp run_folder.cpp
  PUBLIC_LIBS ob_common
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
