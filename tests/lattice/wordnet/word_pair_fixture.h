// A word-pair grammar (ARPA RM format), its word list, and the network
// HTK 3.4.1's HBuild -w made of them: shared by the engine and tool tests.
#pragma once

namespace ghtk::test {

inline const char* kWpGrammar = R"TXT(/* RM style
  word pairs */
>SENTENCE-END
 PoS
 PoH
>PoS
 PoH
 SENTENCE-END
>PoH
 PoS
 REL
 SENTENCE-END
>REL
 SENTENCE-END
)TXT";

// HTK 3.4.1: HBuild -w wp wl out (wl: PoS PoH REL).
inline const char* kWpHtkNet = R"TXT(VERSION=1.0
N=5    L=8    
I=0    W=!NULL               
I=1    W=REL                 
I=2    W=PoH                 
I=3    W=PoS                 
I=4    W=!NULL               
J=0     S=2    E=1    l=-1.10    
J=1     S=0    E=2    l=-0.69    
J=2     S=3    E=2    l=-0.69    
J=3     S=0    E=3    l=-0.69    
J=4     S=2    E=3    l=-1.10    
J=5     S=1    E=4    l=0.00     
J=6     S=2    E=4    l=-1.10    
J=7     S=3    E=4    l=-0.69    
)TXT";

inline const char* kWpWords = "PoS\nPoH\nREL\n";

}  // namespace ghtk::test
