liondance_test(planner_test
  SOURCES
    legality_test.cpp
    search_test.cpp
    connection_bound_test.cpp
    moves_test.cpp
    layout_test.cpp
    plan_svg_test.cpp
    troupe_test.cpp
    high_stand_test.cpp
    flight_test.cpp
  LIBS liondance::planner)
