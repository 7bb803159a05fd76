# written by demFlow; the state itself is in state.fvp
value: 1.2000000000000002
name: "1.2"
index: 2200
deltaT: 0.0010000000000052189
