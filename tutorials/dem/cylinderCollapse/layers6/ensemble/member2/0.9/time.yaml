# written by demFlow; the state itself is in state.fvp
value: 0.90000000000000002
name: "0.9"
index: 1900
deltaT: 0.0010000000000000009
