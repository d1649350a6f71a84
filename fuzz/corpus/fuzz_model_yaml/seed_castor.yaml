# deckhand model configuration
effects: "+castor_friction"
effect_parameters:
  castor_friction: {torque_Nm: 150}
tires: {model: brush, transient: false}
