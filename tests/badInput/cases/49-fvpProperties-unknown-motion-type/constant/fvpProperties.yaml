# 'translat' is not a prescribedMotion
motion:
  tank: { type: translat }
