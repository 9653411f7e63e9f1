# The production code a robot would run: costmap/ (ob_costmap, Nav2 semantics) and perception/
# (ob_perception: sync, segmentation, depth -> cloud). Neither includes sim/, planner/ or runner/,
# nor each other (tests/arch checks it); both use msgs/ and common/.
add_subdirectory(costmap)
add_subdirectory(perception)
