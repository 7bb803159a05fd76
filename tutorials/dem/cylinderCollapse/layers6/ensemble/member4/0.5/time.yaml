# written by demFlow; the state itself is in state.fvp
value: 0.5
name: "0.5"
index: 1500
deltaT: 0.0010000000000000009
