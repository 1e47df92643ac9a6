HResults -A -s -L labels/bcplabs/tri lists/contDepList test/te1.rec test/te2.rec test/te3.rec 
====================== HTK Results Analysis =======================
  Date: Thu Dec 17 12:00:26 2026
  Ref : labels/bcplabs/tri
  Rec : test/te1.rec
      : test/te2.rec
      : test/te3.rec
------------------------ Overall Results --------------------------
SENT: %Correct=0.00 [H=0, S=3, N=3]
WORD: %Corr=81.20, Acc=68.42 [H=108, D=19, S=6, I=17, N=133]
===================================================================
