# written by demFlow; the state itself is in state.fvp
value: -0.90000000000000002
name: "-0.9"
index: 100
deltaT: 0.0010000000000000009
