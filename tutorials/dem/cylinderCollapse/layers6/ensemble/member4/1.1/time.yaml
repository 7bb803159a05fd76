# written by demFlow; the state itself is in state.fvp
value: 1.1000000000000001
name: "1.1"
index: 2100
deltaT: 0.0010000000000049969
