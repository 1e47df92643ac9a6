HResults -A -s -L labels/bcplabs/lbi lists/contDepList test/tr1.rec test/tr2.rec test/tr3.rec test/tr4.rec test/tr5.rec test/tr6.rec test/tr7.rec 
====================== HTK Results Analysis =======================
  Date: Thu Dec 17 12:00:41 2026
  Ref : labels/bcplabs/lbi
  Rec : test/tr1.rec
      : test/tr2.rec
      : test/tr3.rec
      : test/tr4.rec
      : test/tr5.rec
------------------------ Overall Results --------------------------
SENT: %Correct=14.29 [H=1, S=6, N=7]
WORD: %Corr=90.41, Acc=85.39 [H=198, D=15, S=6, I=11, N=219]
===================================================================
