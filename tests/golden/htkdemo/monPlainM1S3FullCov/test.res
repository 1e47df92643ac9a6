HResults -A -s -L labels/bcplabs/mon lists/bcplist test/te1.rec test/te2.rec test/te3.rec 
====================== HTK Results Analysis =======================
  Date: Thu Dec 17 11:59:55 2026
  Ref : labels/bcplabs/mon
  Rec : test/te1.rec
      : test/te2.rec
      : test/te3.rec
------------------------ Overall Results --------------------------
SENT: %Correct=0.00 [H=0, S=3, N=3]
WORD: %Corr=66.92, Acc=60.15 [H=89, D=32, S=12, I=9, N=133]
===================================================================
