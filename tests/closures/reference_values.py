#!/usr/bin/env python3
"""Independent second implementation of Table 2 (Gu et al. 2019) in plain Python/mpmath-free
floating point, used to produce the reference numbers pasted into test_table2_values.cpp.
Written from the paper's equations (and errata.md readings), not from the C++ code."""
from math import sqrt, pi, exp

d, rho, e_p, mu_p, g = 75e-6, 1500.0, 0.9, 0.5, 9.81
A, smin = 1e-18, 1e-9
phic, ag0 = 0.61, 0.58

def g0(f): return (1 - f/2)/(1 - f)**3 + ag0*f**2/(phic - f)**1.5
eta = (1 + e_p)/2
eeff = e_p - 1.5*mu_p*exp(-3*mu_p)

def closures(f, T, div, gd):
    G = g0(f)
    p = rho*f*(1 + 4*eta*f*G)*T
    mub = (1.5 if div < 0 else 1.0)*eta*8/(3*sqrt(pi))*f**2*G*rho*d*sqrt(T)
    musg = 8.0*G*f**2*rho*T*sqrt(d/g)
    musc = (2 + 1.6)/6*(5*sqrt(pi)/(48*G*eta*(2 - eta))*(1 + 8/5*f*eta*G)*(1 + 8/5*eta*(3*eta - 2)*f*G)
                        + 16/5*eta*f**2*G/sqrt(pi))*rho*d*sqrt(T)
    J0 = 12/sqrt(pi)*f**2*G*(1 - eeff**2)*rho*T**1.5/d
    Ju = -3*3.5*(1 - eeff**2)*f**2*rho*G*T
    Jg = 45*f**2*G*(1 - eeff**2)*rho*T**2/d**2*sqrt(d/g)
    Jc = J0 + Ju*div
    F = A*d/(24*smin**2)
    pcoh = p - 3e-3*F/d**2*f**2 + (3.4e-3*F/d**2*(f - 0.2)**2/(phic - f) if f >= 0.2 else 0.0)
    fphi = f*(0.0249*f**3 - 0.0215*f**2 + 0.0048*f + 0.0005)
    tauy = fphi*F/((phic - f)*d**2)
    x = 14*rho*T/tauy
    # W(x) by Newton on w e^w = x (independent of the C++ Fritsch iteration)
    w = 1.0 if x < 3 else __import__('math').log(x)
    for _ in range(100):
        w -= (w*exp(w) - x)/(exp(w)*(w + 1))
    m = rho*pi*d**3/6
    r = eeff**2 - 1e-7*F*d/(m*T)
    ecoh = sqrt(r) if r > 0 else 0.0
    return dict(g0=G, p=p, mu_b=mub, mu_s_g=musg, mu_s_c=musc, mu_s=min(musg, musc), J_0=J0, J_u=Ju,
                J_coll_g=Jg, J_coll_c=Jc, J_coll=min(Jg, Jc), F_coh_max=F, p_coh=pcoh, tau_y=tauy, x=x,
                W_over_x=w/x, shear_stress_coh=min(musg, musc)*gd + tauy*w/x, e_coh=ecoh)

for state in [(0.3, 1e-4, -50.0, 100.0), (0.45, 1e-2, 20.0, 10.0), (0.05, 3e-6, 0.0, 1.0)]:
    print(state)
    for k, v in closures(*state).items():
        print(f"  {{\"{k}\", {v:.17g}}},")
