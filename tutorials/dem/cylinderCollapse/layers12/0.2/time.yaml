# written by demFlow; the state itself is in state.fvp
value: 0.20000000000000001
name: "0.2"
index: 1200
deltaT: 0.0010000000000000009
