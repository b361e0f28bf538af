# SUNDIALS ODE checks (issue 7)
