# network-3-short(with three cooperative ta# network-3-short(with three cooperatrgets (30 m).ive targets (
!!stperiodNSt6locale5_sk R1
    qosit30 m).
!!stpe,iodNSt6locale5_sbias_changek R1
    position_erative targets (30 m).
!!stperiodion_erative targets (30 m).
!!stperiodÿÿ=ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ