HResults -A -s -L labels/bcplabs/rbi lists/contDepList test/te1.rec test/te2.rec test/te3.rec 
====================== HTK Results Analysis =======================
  Date: Thu Dec 17 12:00:48 2026
  Ref : labels/bcplabs/rbi
  Rec : test/te1.rec
      : test/te2.rec
      : test/te3.rec
------------------------ Overall Results --------------------------
SENT: %Correct=0.00 [H=0, S=3, N=3]
WORD: %Corr=75.19, Acc=67.67 [H=100, D=20, S=13, I=10, N=133]
===================================================================
