HResults -A -s -L labels/bcplabs/tri lists/contDepList test/te1.rec test/te2.rec test/te3.rec 
====================== HTK Results Analysis =======================
  Date: Thu Dec 17 12:00:17 2026
  Ref : labels/bcplabs/tri
  Rec : test/te1.rec
      : test/te2.rec
      : test/te3.rec
------------------------ Overall Results --------------------------
SENT: %Correct=0.00 [H=0, S=3, N=3]
WORD: %Corr=72.93, Acc=63.16 [H=97, D=24, S=12, I=13, N=133]
===================================================================
