# written by demFlow; the state itself is in state.fvp
value: 0.60000000000000009
name: "0.6"
index: 1600
deltaT: 0.0010000000000001119
