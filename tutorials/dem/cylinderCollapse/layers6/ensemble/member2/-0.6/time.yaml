# written by demFlow; the state itself is in state.fvp
value: -0.60000000000000009
name: "-0.6"
index: 400
deltaT: 0.00099999999999988987
