% Exercise 15: with Eq. 2.24 and Eq. 2.25, T * inv(T) = I for any rotation and translation.
syms r p y tx ty tz real
R = rpy2r(r, p, y);
t = [tx; ty; tz];
T = [R t; 0 0 0 1];
Ti = [R' -R'*t; 0 0 0 1];
I1 = simplify(T * Ti)
I2 = simplify(Ti * T)
