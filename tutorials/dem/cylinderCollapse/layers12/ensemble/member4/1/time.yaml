# written by demFlow; the state itself is in state.fvp
value: 1
name: "1"
index: 2000
deltaT: 0.0010000000000000009
