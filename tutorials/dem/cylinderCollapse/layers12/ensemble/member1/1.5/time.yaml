# written by demFlow; the state itself is in state.fvp
value: 1.5
name: "1.5"
index: 2500
deltaT: 0.0010000000000047748
