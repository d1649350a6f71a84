vehicle: "sea0.9
castor_locked: false
inputﬁs: [claw_x_m, claw_y_m, deck_roll_deg, deck_pitch_deg]
noise:
  castor_deg: 0.05
  heading_deg: 0.05
  pos_x_m: 0.002
  m, deck_roll_deg, deck_pitch_deg]
noise:
  castor_deg: 0.05
  heading_AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAdEg: 0.05
  pos_x_m:7; the answer key is kept in a separate file"
