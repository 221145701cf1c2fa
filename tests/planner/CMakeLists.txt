# planner tests
