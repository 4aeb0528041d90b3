start_state:
  joints_st