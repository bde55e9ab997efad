% Exercise 19: for matrices, e^X e^Y is not e^(X+Y); the series differ first at the second
% order, by (XY - YX)/2.
X = skew([0.3 0 0]);
Y = skew([0 0.4 0]);
D = expm(X) * expm(Y) - expm(X + Y)
nD = norm(D)
C = (X * Y - Y * X) / 2
