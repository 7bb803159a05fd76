# written by demFlow; the state itself is in state.fvp
value: 0.10000000000000001
name: "0.1"
index: 1100
deltaT: 0.0010000000000000009
