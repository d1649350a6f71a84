# deckhand::tire_fit: fitting Magic Formula coefficients to tire-rig data (Ceres Solver).
deckhand_add_library(tire_fit
  SOURCES
    src/rig_data.cpp
    src/rig_generator.cpp
    src/fit_rules.cpp
    src/fit_solver.cpp
    src/identifiability.cpp
    src/similarity_stiffness_fit.cpp
    src/mf_fit.cpp
    src/fit_report.cpp
  PUBLIC_DEPS deckhand::tire_model deckhand::tire_io
  PRIVATE_DEPS Ceres::ceres
)
