HResults -A -s -L labels/bcplabs/lbi lists/contDepList test/te1.rec test/te2.rec test/te3.rec 
====================== HTK Results Analysis =======================
  Date: Thu Dec 17 12:00:42 2026
  Ref : labels/bcplabs/lbi
  Rec : test/te1.rec
      : test/te2.rec
      : test/te3.rec
------------------------ Overall Results --------------------------
SENT: %Correct=0.00 [H=0, S=3, N=3]
WORD: %Corr=76.69, Acc=69.92 [H=102, D=20, S=11, I=9, N=133]
===================================================================
