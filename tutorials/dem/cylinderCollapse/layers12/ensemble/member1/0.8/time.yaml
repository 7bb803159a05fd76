# written by demFlow; the state itself is in state.fvp
value: 0.80000000000000004
name: "0.8"
index: 1800
deltaT: 0.0010000000000000009
