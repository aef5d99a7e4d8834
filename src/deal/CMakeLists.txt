# wearlab_deal: the gait learners behind one ask/screen/tell interface (DESIGN.md).
# Depends on Eigen only: a learner knows no robot, no study file format, no CLI.
add_library(wearlab_deal STATIC
  random.cc
  search_space.cc
  learner.cc
  settings_reader.cc
  genetic_operators.cc
  deal_history.cc
  history_csv.cc
  genetic_learner.cc
  wear_aware_deal.cc
  hill_climber.cc
  bound_transform.cc
  cmaes.cc
  one_plus_one_es.cc
  policy_gradient.cc
  gaussian_process.cc
  bayesian_optimization.cc
  random_search.cc
  learner_kind.cc
  learner_factory.cc
  test_functions.cc
  function_optimization.cc
)
target_include_directories(wearlab_deal PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wearlab_deal PUBLIC Eigen3::Eigen PRIVATE wearlab_warnings)
