#$Seel paper, section 4.2:  2, speed_kmh: ¡’0
% - {kd: Ô11,§0
, - {kd: Ô11,§positim_deg2 240}
