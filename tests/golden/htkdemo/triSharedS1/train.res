HResults -A -s -L labels/bcplabs/tri lists/contDepList test/tr1.rec test/tr2.rec test/tr3.rec test/tr4.rec test/tr5.rec test/tr6.rec test/tr7.rec 
====================== HTK Results Analysis =======================
  Date: Thu Dec 17 12:00:26 2026
  Ref : labels/bcplabs/tri
  Rec : test/tr1.rec
      : test/tr2.rec
      : test/tr3.rec
      : test/tr4.rec
      : test/tr5.rec
------------------------ Overall Results --------------------------
SENT: %Correct=0.00 [H=0, S=7, N=7]
WORD: %Corr=89.95, Acc=84.02 [H=197, D=17, S=5, I=13, N=219]
===================================================================
