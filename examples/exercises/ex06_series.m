% Exercise 6: the matrix exponential by its power series. How many terms match expm to
% MATLAB's short format (four decimal places)?
S = skew([2 3 4] / norm([2 3 4])) * 0.5;
E = expm(S);
approx = zeros(3);
term = eye(3);
n = 0;
while max(max(abs(approx - E))) >= 0.5e-4
  approx = approx + term;
  n = n + 1;
  term = term * S / n;
end
n
approx
