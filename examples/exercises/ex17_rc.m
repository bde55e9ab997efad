% Exercise 17: rotating a frame about a point C (Sect. 2.1.2.2): RC = transl2(C) * R * transl2(-C).
syms theta cx cy real
RC = simplify(transl2(cx, cy) * trot2(theta) * transl2(-cx, -cy))
% The book's case: C = (1, 2), theta = 2.
RCn = double(subs(RC, [theta cx cy], [2 1 2]))
