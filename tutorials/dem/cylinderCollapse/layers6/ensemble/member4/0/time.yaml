# written by demFlow; the state itself is in state.fvp
value: 0
name: "0"
index: 1000
deltaT: 0.001
