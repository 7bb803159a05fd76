# written by demFlow; the state itself is in state.fvp
value: 1.4000000000000001
name: "1.4"
index: 2400
deltaT: 0.0010000000000049969
