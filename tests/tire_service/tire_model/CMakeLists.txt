deckhand_add_test(tire_model_tests
  SOURCES
    model_registry_test.cpp
    magic_formula_test.cpp
    mfeval_reference_test.cpp
    magic_formula_backward_test.cpp
    tire_side_test.cpp
    similarity_test.cpp
    smiley_horne_test.cpp
    brush_test.cpp
    contact_point_transient_test.cpp
    elasto_plastic_test.cpp
    incremental_tangent_test.cpp
    wheel_step_test.cpp
  DEPS deckhand::tire_model deckhand::tire_io
  LABELS tire
)
