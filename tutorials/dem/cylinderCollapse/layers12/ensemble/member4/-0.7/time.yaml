# written by demFlow; the state itself is in state.fvp
value: -0.70000000000000007
name: "-0.7"
index: 300
deltaT: 0.0010000000000000009
