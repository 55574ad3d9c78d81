# Expected values of Metrics.OvershootingSecondOrderResponseWithFaultDip (metrics_test.cpp), from the
# closed-form response with mpmath: python3 tests/reports/second_order_expected.py
from mpmath import mp, mpf, exp, cos, sin, sqrt, pi, findroot, quad, log
mp.dps = 30
z, wn = mpf('0.5'), mpf(4)
wd = wn*sqrt(1-z*z)
I, T = mpf('1.5'), mpf('1.0'); S = T - I
t0, tf, tend = mpf(1), mpf(6), mpf(12)
P, tau = mpf('0.1'), mpf('0.5')
def h(x): return exp(-z*wn*x)*(cos(wd*x) + z/sqrt(1-z*z)*sin(wd*x))
def dip(xf): return -P*abs(S)*(xf/tau)*exp(1-xf/tau) if xf >= 0 else mpf(0)
def y(t):
    if t < t0: return I
    return I + S*(1-h(t-t0)) + dip(t-tf)
def e(t): return y(t) - T
band = mpf('0.02')*abs(S)
print("overshoot % analytic", 100*exp(-pi*z/sqrt(1-z*z)))
# rise
def first_root(f, a, b, n=200000):
    step=(b-a)/n; x=a; fa=f(a)
    for i in range(n):
        xb=x+step; fb=f(xb)
        if fa*fb<=0: return findroot(f,(x,xb),solver='anderson')
        x, fa = xb, fb
def last_root(f, a, b, n=200000):
    step=(b-a)/n; x=b; fb=f(b)
    for i in range(n):
        xa=x-step; fa=f(xa)
        if fa*fb<=0: return findroot(f,(xa,x),solver='anderson')
        x, fb = xa, fa
mp.dps=20
p = lambda t: (y(t)-I)/S
t10 = first_root(lambda t: p(t)-mpf('0.1'), t0, tf, 5000)
t90 = first_root(lambda t: p(t)-mpf('0.9'), t0, tf, 5000)
print("t10", t10, "t90", t90, "rise", t90-t10)
ts = last_root(lambda t: abs(e(t))-band, t0, tf-mpf('1e-9'), 5000)
print("settling", ts - t0)
tr = last_root(lambda t: abs(e(t))-band, tf, tend, 6000)
print("recovery", tr - tf)
# peak after fault
import mpmath
xs = mpmath.findroot(lambda t: mpmath.diff(lambda u: e(u), t), tf+tau)
print("peak dev m", abs(e(xs)), "pct", abs(e(xs))/abs(S)*100, "at", xs)
W=2
sse_abs = quad(lambda t: abs(e(t)), [tend-W, tend])/W
sse_sig = quad(lambda t: e(t), [tend-W, tend])/W
print("sse abs %", sse_abs/abs(S)*100, "signed %", sse_sig/S*100)
rmse_f = sqrt(quad(lambda t: e(t)**2, [tf, tend])/(tend-tf))
print("rmse after fault", rmse_f)
