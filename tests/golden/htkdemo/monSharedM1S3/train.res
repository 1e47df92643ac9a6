HResults -A -s -L labels/bcplabs/mon lists/bcplist test/tr1.rec test/tr2.rec test/tr3.rec test/tr4.rec test/tr5.rec test/tr6.rec test/tr7.rec 
====================== HTK Results Analysis =======================
  Date: Thu Dec 17 12:00:09 2026
  Ref : labels/bcplabs/mon
  Rec : test/tr1.rec
      : test/tr2.rec
      : test/tr3.rec
      : test/tr4.rec
      : test/tr5.rec
------------------------ Overall Results --------------------------
SENT: %Correct=0.00 [H=0, S=7, N=7]
WORD: %Corr=77.63, Acc=74.89 [H=170, D=37, S=12, I=6, N=219]
===================================================================
