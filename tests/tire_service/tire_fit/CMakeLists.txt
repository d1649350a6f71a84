deckhand_add_test(tire_fit_tests
  SOURCES
    mf_fit_test.cpp
  DEPS deckhand::tire_fit
  LABELS tire
)

# The fit's internal pieces (tire_service/tire_fit/src/*.hpp).
deckhand_add_test(tire_fit_detail_tests
  SOURCES identifiability_test.cpp
  DEPS deckhand::tire_fit Ceres::ceres Eigen3::Eigen
  LABELS tire
)
target_include_directories(tire_fit_detail_tests PRIVATE ${PROJECT_SOURCE_DIR}/tire_service/tire_fit/src)
