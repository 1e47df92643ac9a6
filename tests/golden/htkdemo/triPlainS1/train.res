HResults -A -s -L labels/bcplabs/tri lists/contDepList test/tr1.rec test/tr2.rec test/tr3.rec test/tr4.rec test/tr5.rec test/tr6.rec test/tr7.rec 
====================== HTK Results Analysis =======================
  Date: Thu Dec 17 12:00:16 2026
  Ref : labels/bcplabs/tri
  Rec : test/tr1.rec
      : test/tr2.rec
      : test/tr3.rec
      : test/tr4.rec
      : test/tr5.rec
------------------------ Overall Results --------------------------
SENT: %Correct=28.57 [H=2, S=5, N=7]
WORD: %Corr=93.61, Acc=91.32 [H=205, D=13, S=1, I=5, N=219]
===================================================================
