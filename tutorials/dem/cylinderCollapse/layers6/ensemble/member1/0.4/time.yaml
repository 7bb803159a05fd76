# written by demFlow; the state itself is in state.fvp
value: 0.40000000000000002
name: "0.4"
index: 1400
deltaT: 0.0010000000000000009
