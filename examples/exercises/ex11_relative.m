% Exercise 11: two frames {A} and {B}, the rotation between them both ways, as angle and
% axis, and as a twist.
RA = rotx(0.3) * roty(0.2);
RB = rotz(0.5) * rotx(-0.1);
RAB = RA' * RB
RBA = RB' * RA
[thAB, vAB] = tr2angvec(RAB)
[thBA, vBA] = tr2angvec(RBA)
twAB = Twist(r2t(RAB));
SAB = twAB.S
