# network-3)shorT(with thrseedoçÿÿÿÿÿÿÿÿÿ m).
!!s2periodNSt6locale5_s   position0 m).
!!sÿÿÿÿÿÿÿÿÿÿÿrnÿ_gameÿÿÿÿÿÿget0 (30 m).
!!sÿÿÿÿÿÿÿÿÿÿÿrnÿ_gameÿÿ.
!!s2periodr@·Í)NÒ~ÿÿÿÿÿÿÿÿ m).
!!s2periodNSt6locale,_s   position0 m).
!!sÿÿÿÿÿÿÿÿÿÿÿrnÿ_gameÿÿÿÿÿÿget0 (30 m).
!!sÿÿÿÿÿÿÿÿÿÿÿrnÿ_ÿ m).
!!s2periodr@·Í)NÒ~ÿÿÿÿÿÿÿÿ m).
!!s2periodNSt6locale5_s   position0 m).
!!sÿÿÿÿÿÿÿÿÿÿÿrnÿ_gameÿÿÿÿÿÿget0 (3ÿÿ m)etwork-3)shorT(with thrseedoçÿÿÿÿÿÿÿÿÿÿ m).
!!s2periodr@·Í)NÒ~ÿÿÿÿÿÿÿÿ m).
!!s2periodNSt6locale5_s   position0 m).
!!sÿÿÿÿÿÿÿÿÿÿÿrnÿ_gameÿÿÿÿÿÿget0 (3ÿÿ m).
!!s2periodr@·Í)NÒ~ÿÿÿÿÿÿÿÿ m).
!!s2periodNSt6locale5_s   position0 m).
!!sÿÿÿÿÿÿÿÿÿÿÿrnÿ_gameÿÿÿÿÿÿget0 (30 m).
!!sÿÿÿÿÿÿÿÿÿÿÿrnÿ_gameÿÿ.
!!s2periodr@·Í)NÒ~ÿÿÿÿÿÿÿÿ m).
!!s2periodNSt6locale5_s   position0 m).
!!sÿÿÿÿÿÿÿÿÿÿÿrnÿ_gameÿÿÿÿÿÿget0 (30 m).
!!sÿÿÿÿÿÿÿÿÿÿÿrnÿ_gameÿÿÿÿÿÿÿÿ0 m).
!!sÿÿÿÿÿÿÿÿÿÿÿrnÿ_gameÿÿÿÿÿÿÿÿÿÿÿÿ