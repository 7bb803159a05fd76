# written by demFlow; the state itself is in state.fvp
value: 0.30000000000000004
name: "0.3"
index: 1300
deltaT: 0.0010000000000000564
