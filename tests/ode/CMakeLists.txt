# tests of the SUNDIALS ODE checks
