# written by demFlow; the state itself is in state.fvp
value: 1.3
name: "1.3"
index: 2300
deltaT: 0.0010000000000049969
