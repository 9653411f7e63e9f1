# ob_records: the typed results of a run (GoalRecord, one per goal) and their text forms at the
# file boundary: runs.jsonl lines and summary.csv rows. Written by the runner, read by the report.
ob_add_library(ob_records
  SOURCES results.cpp
  PUBLIC_LIBS ob_common
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
