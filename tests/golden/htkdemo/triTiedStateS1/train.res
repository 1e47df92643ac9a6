HResults -A -s -L labels/bcplabs/tri lists/contDepList test/tr1.rec test/tr2.rec test/tr3.rec test/tr4.rec test/tr5.rec test/tr6.rec test/tr7.rec 
====================== HTK Results Analysis =======================
  Date: Thu Dec 17 12:00:34 2026
  Ref : labels/bcplabs/tri
  Rec : test/tr1.rec
      : test/tr2.rec
      : test/tr3.rec
      : test/tr4.rec
      : test/tr5.rec
------------------------ Overall Results --------------------------
SENT: %Correct=14.29 [H=1, S=6, N=7]
WORD: %Corr=91.32, Acc=88.58 [H=200, D=18, S=1, I=6, N=219]
===================================================================
