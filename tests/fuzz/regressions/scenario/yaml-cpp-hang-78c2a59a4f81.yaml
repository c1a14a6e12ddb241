# Seel padkmh∆Ë"turns": í0
% - {kd: ‘11,ß0
% - {kà: ‘11: í0
% - {kd: ‘11,ß0
% - {kà:ßpo
,ß,ßpo
