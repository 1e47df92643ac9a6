HResults -A -s -L labels/bcplabs/tri lists/contDepList test/te1.rec test/te2.rec test/te3.rec 
====================== HTK Results Analysis =======================
  Date: Thu Dec 17 12:00:35 2026
  Ref : labels/bcplabs/tri
  Rec : test/te1.rec
      : test/te2.rec
      : test/te3.rec
------------------------ Overall Results --------------------------
SENT: %Correct=0.00 [H=0, S=3, N=3]
WORD: %Corr=75.94, Acc=62.41 [H=101, D=27, S=5, I=18, N=133]
===================================================================
