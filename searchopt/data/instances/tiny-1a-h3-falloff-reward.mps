* Source:     Pyomo MPS Writer
* Format:     Free MPS
*
NAME searchopt_joint
OBJSENSE
 MAX
ROWS
 N  x132
 E  c_e_x133_
 E  c_e_x134_
 L  c_u_x135_
 E  c_e_x136_
 L  c_u_x137_
 E  c_e_x138_
 L  c_u_x139_
 E  c_e_x140_
 L  c_u_x141_
 E  c_e_x142_
 L  c_u_x143_
 E  c_e_x144_
 L  c_u_x145_
 E  c_e_x146_
 L  c_u_x147_
 E  c_e_x148_
 L  c_u_x149_
 E  c_e_x150_
 L  c_u_x151_
 E  c_e_x152_
 L  c_u_x153_
 E  c_e_x154_
 L  c_u_x155_
 E  c_e_x156_
 L  c_u_x157_
 E  c_e_x158_
 L  c_u_x159_
 E  c_e_x160_
 L  c_u_x161_
 E  c_e_x162_
 L  c_u_x163_
 E  c_e_x164_
 L  c_u_x165_
 E  c_e_x166_
 L  c_u_x167_
 E  c_e_x168_
 L  c_u_x169_
 E  c_e_x170_
 L  c_u_x171_
 E  c_e_x172_
 L  c_u_x173_
 E  c_e_x174_
 L  c_u_x175_
 E  c_e_x176_
 L  c_u_x177_
 E  c_e_x178_
 L  c_u_x179_
 E  c_e_x180_
 L  c_u_x181_
 E  c_e_x182_
 L  c_u_x183_
 E  c_e_x184_
 L  c_u_x185_
 E  c_e_x186_
 L  c_u_x187_
 E  c_e_x188_
 L  c_u_x189_
 E  c_e_x190_
 L  c_u_x191_
 E  c_e_x192_
 L  c_u_x193_
 E  c_e_x194_
 L  c_u_x195_
 E  c_e_x196_
 L  c_u_x197_
 E  c_e_x198_
 L  c_u_x199_
 E  c_e_x200_
 L  c_u_x201_
 E  c_e_x202_
 L  c_u_x203_
 E  c_e_x204_
 L  c_u_x205_
 L  c_u_x206_
 L  c_u_x207_
 L  c_u_x208_
 L  c_u_x209_
 L  c_u_x210_
 L  c_u_x211_
 L  c_u_x212_
 L  c_u_x213_
COLUMNS
     x1 c_e_x134_ -1
     x1 c_u_x211_ -0.036830286225383757
     x2 c_e_x136_ -1
     x2 c_u_x208_ -0.018059899279914839
     x3 c_e_x136_ -1
     x3 c_u_x211_ -0.044118251181379207
     x4 c_e_x138_ -1
     x4 c_u_x208_ -0.025616383896489594
     x5 c_e_x138_ -1
     x5 c_u_x213_ -0.010716725458364721
     x6 c_e_x138_ -1
     x6 c_u_x211_ -0.03615627480675989
     x7 c_e_x140_ -1
     x7 c_u_x208_ -0.025406414169818828
     x8 c_e_x140_ -1
     x8 c_u_x213_ -0.014412759252567109
     x9 c_e_x142_ -1
     x9 c_u_x208_ -0.017887063770196575
     x10 c_e_x142_ -1
     x10 c_u_x210_ -0.0045888410169591873
     x10 c_u_x213_ -0.0082060619609914121
     x11 c_e_x142_ -1
     x11 c_u_x213_ -0.011395122988858017
     x12 c_e_x144_ -1
     x12 c_u_x213_ -0.008714940300106706
     x13 c_e_x146_ -1
     x13 c_u_x208_ -0.020891483088203384
     x14 c_e_x146_ -1
     x14 c_u_x210_ -0.0046111253700294123
     x14 c_u_x213_ -0.0082459122807952683
     x15 c_e_x146_ -1
     x15 c_u_x213_ -0.012885529339523775
     x16 c_e_x148_ -1
     x16 c_u_x208_ -0.026898988534981308
     x17 c_e_x148_ -1
     x17 c_u_x213_ -0.013308989337043891
     x18 c_e_x150_ -1
     x18 c_u_x208_ -0.023256670806025274
     x19 c_e_x150_ -1
     x19 c_u_x213_ -0.0091765139731264673
     x20 c_e_x150_ -1
     x20 c_u_x211_ -0.040488768901886622
     x21 c_e_x152_ -1
     x21 c_u_x208_ -0.022327465331687991
     x22 c_e_x152_ -1
     x22 c_u_x211_ -0.049779159704965756
     x23 c_e_x154_ -1
     x23 c_u_x208_ -0.017823354978562692
     x24 c_e_x154_ -1
     x24 c_u_x211_ -0.047420847541553429
     x25 c_e_x156_ -1
     x25 c_u_x211_ -0.032004528732746264
     x26 c_e_x158_ -1
     x26 c_u_x207_ -0.005682209781128913
     x27 c_e_x158_ -1
     x27 c_u_x211_ -0.042461763156906321
     x28 c_e_x160_ -1
     x28 c_u_x207_ -0.0054782278830968825
     x29 c_e_x160_ -1
     x29 c_u_x211_ -0.0466163683532691
     x30 c_e_x162_ -1
     x30 c_u_x211_ -0.036830286225383757
     x31 c_e_x164_ -1
     x31 c_u_x207_ -0.0056115590832482454
     x32 c_e_x164_ -1
     x32 c_u_x211_ -0.047332387091273555
     x33 c_e_x166_ -1
     x33 c_u_x207_ -0.0055698031155461056
     x34 c_e_x166_ -1
     x34 c_u_x211_ -0.040699135568776357
     x35 c_e_x168_ -1
     x35 c_u_x211_ -0.034244108914043468
     x36 c_e_x170_ -1
     x36 c_u_x208_ -0.018730994559581184
     x37 c_e_x170_ -1
     x37 c_u_x211_ -0.049399608377690127
     x38 c_e_x172_ -1
     x38 c_u_x208_ -0.022465259980873231
     x39 c_e_x172_ -1
     x39 c_u_x211_ -0.047829721066736816
     x40 c_e_x174_ -1
     x40 c_u_x208_ -0.026071054629183452
     x41 c_e_x174_ -1
     x41 c_u_x213_ -0.011091793325689287
     x42 c_e_x174_ -1
     x42 c_u_x211_ -0.034988707052675955
     x43 c_e_x176_ -1
     x43 c_u_x208_ -0.024871217829436899
     x44 c_e_x176_ -1
     x44 c_u_x213_ -0.014471306289209307
     x45 c_e_x178_ -1
     x45 c_u_x208_ -0.017128710446952345
     x46 c_e_x178_ -1
     x46 c_u_x210_ -0.0045546607196819263
     x46 c_u_x213_ -0.0081449385452387838
     x47 c_e_x178_ -1
     x47 c_u_x213_ -0.011021446818175892
     x48 c_e_x180_ -1
     x48 c_u_x208_ -0.01683091483957571
     x49 c_e_x180_ -1
     x49 c_u_x211_ -0.04395356209603607
     x50 c_e_x182_ -1
     x50 c_u_x208_ -0.018893725820159683
     x51 c_e_x182_ -1
     x51 c_u_x211_ -0.032294399569801818
     x52 c_e_x184_ -1
     x52 c_u_x208_ -0.020133957912515366
     x53 c_e_x184_ -1
     x53 c_u_x211_ -0.048332143171242216
     x54 c_e_x186_ -1
     x54 c_u_x211_ -0.051241804877887084
     x55 c_e_x188_ -1
     x55 c_u_x211_ -0.036830286225383757
     x56 c_e_x190_ -1
     x56 c_u_x211_ -0.052789834933545207
     x57 c_e_x192_ -1
     x57 c_u_x208_ -0.020296887399189324
     x58 c_e_x192_ -1
     x58 c_u_x211_ -0.046754657816486286
     x59 c_e_x194_ -1
     x59 c_u_x208_ -0.018459951046501302
     x60 c_e_x194_ -1
     x60 c_u_x211_ -0.030705265920014532
     x61 c_e_x196_ -1
     x61 c_u_x211_ -0.029129771975739193
     x62 c_e_x198_ -1
     x62 c_u_x211_ -0.043365098976859549
     x63 c_e_x200_ -1
     x63 c_u_x208_ -0.021643061088423326
     x64 c_e_x200_ -1
     x64 c_u_x211_ -0.052712199827869378
     x65 c_e_x202_ -1
     x65 c_u_x207_ -0.0056516547885916198
     x66 c_e_x202_ -1
     x66 c_u_x211_ -0.041942477479172451
     x67 c_e_x204_ -1
     x67 c_u_x207_ -0.0055217887953518197
     x68 c_e_x204_ -1
     x68 c_u_x211_ -0.046877505791932568
     x69 c_e_x133_ 1
     x69 c_u_x135_ -1
     x69 c_u_x137_ -1
     x69 c_u_x139_ -1
     x69 c_u_x141_ -1
     x69 c_u_x143_ -1
     x69 c_u_x145_ -1
     x69 c_u_x147_ -1
     x69 c_u_x149_ -1
     x69 c_u_x151_ -1
     x69 c_u_x209_ -0.011365926258045406
     x69 c_u_x212_ -0.020325283611456482
     x70 c_e_x133_ 1
     x70 c_u_x135_ -1
     x70 c_u_x137_ -1
     x70 c_u_x153_ -1
     x70 c_u_x155_ -1
     x70 c_u_x157_ -1
     x70 c_u_x159_ -1
     x70 c_u_x161_ -1
     x70 c_u_x206_ -0.013572580226505078
     x71 c_e_x133_ 1
     x71 c_u_x135_ -1
     x71 c_u_x137_ -1
     x71 c_u_x153_ -1
     x71 c_u_x155_ -1
     x71 c_u_x157_ -1
     x72 c_e_x133_ 1
     x72 c_u_x163_ -1
     x72 c_u_x165_ -1
     x72 c_u_x167_ -1
     x72 c_u_x169_ -1
     x72 c_u_x171_ -1
     x72 c_u_x173_ -1
     x72 c_u_x175_ -1
     x72 c_u_x177_ -1
     x72 c_u_x179_ -1
     x72 c_u_x206_ -0.013572580226505078
     x72 c_u_x209_ -0.011365926258045406
     x72 c_u_x212_ -0.020325283611456482
     x73 c_e_x133_ 1
     x73 c_u_x163_ -1
     x73 c_u_x165_ -1
     x73 c_u_x167_ -1
     x73 c_u_x169_ -1
     x73 c_u_x171_ -1
     x73 c_u_x173_ -1
     x73 c_u_x181_ -1
     x73 c_u_x206_ -0.013572580226505078
     x74 c_e_x133_ 1
     x74 c_u_x163_ -1
     x74 c_u_x165_ -1
     x74 c_u_x167_ -1
     x74 c_u_x183_ -1
     x74 c_u_x185_ -1
     x74 c_u_x187_ -1
     x74 c_u_x206_ -0.013572580226505078
     x75 c_e_x133_ 1
     x75 c_u_x189_ -1
     x75 c_u_x191_ -1
     x75 c_u_x193_ -1
     x75 c_u_x195_ -1
     x75 c_u_x197_ -1
     x75 c_u_x199_ -1
     x75 c_u_x201_ -1
     x76 c_e_x133_ 1
     x76 c_u_x189_ -1
     x76 c_u_x191_ -1
     x76 c_u_x193_ -1
     x76 c_u_x195_ -1
     x76 c_u_x197_ -1
     x76 c_u_x203_ -1
     x76 c_u_x205_ -1
     x76 c_u_x206_ -0.013572580226505078
     x77 c_e_x134_ 1
     x77 c_u_x135_ 1
     x78 c_e_x136_ 1
     x78 c_u_x137_ 1
     x79 c_e_x138_ 1
     x79 c_u_x139_ 1
     x80 c_e_x140_ 1
     x80 c_u_x141_ 1
     x81 c_e_x142_ 1
     x81 c_u_x143_ 1
     x82 c_e_x144_ 1
     x82 c_u_x145_ 1
     x83 c_e_x146_ 1
     x83 c_u_x147_ 1
     x84 c_e_x148_ 1
     x84 c_u_x149_ 1
     x85 c_e_x150_ 1
     x85 c_u_x151_ 1
     x86 c_e_x152_ 1
     x86 c_u_x153_ 1
     x87 c_e_x154_ 1
     x87 c_u_x155_ 1
     x88 c_e_x156_ 1
     x88 c_u_x157_ 1
     x89 c_e_x158_ 1
     x89 c_u_x159_ 1
     x90 c_e_x160_ 1
     x90 c_u_x161_ 1
     x94 c_e_x162_ 1
     x94 c_u_x163_ 1
     x95 c_e_x164_ 1
     x95 c_u_x165_ 1
     x96 c_e_x166_ 1
     x96 c_u_x167_ 1
     x97 c_e_x168_ 1
     x97 c_u_x169_ 1
     x98 c_e_x170_ 1
     x98 c_u_x171_ 1
     x99 c_e_x172_ 1
     x99 c_u_x173_ 1
     x100 c_e_x174_ 1
     x100 c_u_x175_ 1
     x101 c_e_x176_ 1
     x101 c_u_x177_ 1
     x102 c_e_x178_ 1
     x102 c_u_x179_ 1
     x103 c_e_x180_ 1
     x103 c_u_x181_ 1
     x110 c_e_x182_ 1
     x110 c_u_x183_ 1
     x111 c_e_x184_ 1
     x111 c_u_x185_ 1
     x112 c_e_x186_ 1
     x112 c_u_x187_ 1
     x113 c_e_x188_ 1
     x113 c_u_x189_ 1
     x114 c_e_x190_ 1
     x114 c_u_x191_ 1
     x115 c_e_x192_ 1
     x115 c_u_x193_ 1
     x116 c_e_x194_ 1
     x116 c_u_x195_ 1
     x122 c_e_x196_ 1
     x122 c_u_x197_ 1
     x123 c_e_x198_ 1
     x123 c_u_x199_ 1
     x124 c_e_x200_ 1
     x124 c_u_x201_ 1
     x125 c_e_x202_ 1
     x125 c_u_x203_ 1
     x126 c_e_x204_ 1
     x126 c_u_x205_ 1
     x127 x132 1
     x127 c_u_x206_ 1
     x127 c_u_x207_ 1
     x128 x132 1
     x128 c_u_x208_ 1
     x129 x132 1
     x129 c_u_x209_ 1
     x129 c_u_x210_ 1
     x130 x132 1
     x130 c_u_x211_ 1
     x131 x132 1
     x131 c_u_x212_ 1
     x131 c_u_x213_ 1
RHS
     RHS c_e_x133_ 1
     RHS c_e_x134_ 0
     RHS c_u_x135_ 0
     RHS c_e_x136_ 0
     RHS c_u_x137_ 0
     RHS c_e_x138_ 0
     RHS c_u_x139_ 0
     RHS c_e_x140_ 0
     RHS c_u_x141_ 0
     RHS c_e_x142_ 0
     RHS c_u_x143_ 0
     RHS c_e_x144_ 0
     RHS c_u_x145_ 0
     RHS c_e_x146_ 0
     RHS c_u_x147_ 0
     RHS c_e_x148_ 0
     RHS c_u_x149_ 0
     RHS c_e_x150_ 0
     RHS c_u_x151_ 0
     RHS c_e_x152_ 0
     RHS c_u_x153_ 0
     RHS c_e_x154_ 0
     RHS c_u_x155_ 0
     RHS c_e_x156_ 0
     RHS c_u_x157_ 0
     RHS c_e_x158_ 0
     RHS c_u_x159_ 0
     RHS c_e_x160_ 0
     RHS c_u_x161_ 0
     RHS c_e_x162_ 0
     RHS c_u_x163_ 0
     RHS c_e_x164_ 0
     RHS c_u_x165_ 0
     RHS c_e_x166_ 0
     RHS c_u_x167_ 0
     RHS c_e_x168_ 0
     RHS c_u_x169_ 0
     RHS c_e_x170_ 0
     RHS c_u_x171_ 0
     RHS c_e_x172_ 0
     RHS c_u_x173_ 0
     RHS c_e_x174_ 0
     RHS c_u_x175_ 0
     RHS c_e_x176_ 0
     RHS c_u_x177_ 0
     RHS c_e_x178_ 0
     RHS c_u_x179_ 0
     RHS c_e_x180_ 0
     RHS c_u_x181_ 0
     RHS c_e_x182_ 0
     RHS c_u_x183_ 0
     RHS c_e_x184_ 0
     RHS c_u_x185_ 0
     RHS c_e_x186_ 0
     RHS c_u_x187_ 0
     RHS c_e_x188_ 0
     RHS c_u_x189_ 0
     RHS c_e_x190_ 0
     RHS c_u_x191_ 0
     RHS c_e_x192_ 0
     RHS c_u_x193_ 0
     RHS c_e_x194_ 0
     RHS c_u_x195_ 0
     RHS c_e_x196_ 0
     RHS c_u_x197_ 0
     RHS c_e_x198_ 0
     RHS c_u_x199_ 0
     RHS c_e_x200_ 0
     RHS c_u_x201_ 0
     RHS c_e_x202_ 0
     RHS c_u_x203_ 0
     RHS c_e_x204_ 0
     RHS c_u_x205_ 0
     RHS c_u_x206_ 0
     RHS c_u_x207_ 0
     RHS c_u_x208_ 0
     RHS c_u_x209_ 0
     RHS c_u_x210_ 0
     RHS c_u_x211_ 0
     RHS c_u_x212_ 0
     RHS c_u_x213_ 0
BOUNDS
 BV BOUND x1
 BV BOUND x2
 BV BOUND x3
 BV BOUND x4
 BV BOUND x5
 BV BOUND x6
 BV BOUND x7
 BV BOUND x8
 BV BOUND x9
 BV BOUND x10
 BV BOUND x11
 BV BOUND x12
 BV BOUND x13
 BV BOUND x14
 BV BOUND x15
 BV BOUND x16
 BV BOUND x17
 BV BOUND x18
 BV BOUND x19
 BV BOUND x20
 BV BOUND x21
 BV BOUND x22
 BV BOUND x23
 BV BOUND x24
 BV BOUND x25
 BV BOUND x26
 BV BOUND x27
 BV BOUND x28
 BV BOUND x29
 BV BOUND x30
 BV BOUND x31
 BV BOUND x32
 BV BOUND x33
 BV BOUND x34
 BV BOUND x35
 BV BOUND x36
 BV BOUND x37
 BV BOUND x38
 BV BOUND x39
 BV BOUND x40
 BV BOUND x41
 BV BOUND x42
 BV BOUND x43
 BV BOUND x44
 BV BOUND x45
 BV BOUND x46
 BV BOUND x47
 BV BOUND x48
 BV BOUND x49
 BV BOUND x50
 BV BOUND x51
 BV BOUND x52
 BV BOUND x53
 BV BOUND x54
 BV BOUND x55
 BV BOUND x56
 BV BOUND x57
 BV BOUND x58
 BV BOUND x59
 BV BOUND x60
 BV BOUND x61
 BV BOUND x62
 BV BOUND x63
 BV BOUND x64
 BV BOUND x65
 BV BOUND x66
 BV BOUND x67
 BV BOUND x68
 BV BOUND x69
 BV BOUND x70
 BV BOUND x71
 BV BOUND x72
 BV BOUND x73
 BV BOUND x74
 BV BOUND x75
 BV BOUND x76
 LO BOUND x77 0
 UP BOUND x77 1
 LO BOUND x78 0
 UP BOUND x78 1
 LO BOUND x79 0
 UP BOUND x79 1
 LO BOUND x80 0
 UP BOUND x80 1
 LO BOUND x81 0
 UP BOUND x81 1
 LO BOUND x82 0
 UP BOUND x82 1
 LO BOUND x83 0
 UP BOUND x83 1
 LO BOUND x84 0
 UP BOUND x84 1
 LO BOUND x85 0
 UP BOUND x85 1
 LO BOUND x86 0
 UP BOUND x86 1
 LO BOUND x87 0
 UP BOUND x87 1
 LO BOUND x88 0
 UP BOUND x88 1
 LO BOUND x89 0
 UP BOUND x89 1
 LO BOUND x90 0
 UP BOUND x90 1
 LO BOUND x94 0
 UP BOUND x94 1
 LO BOUND x95 0
 UP BOUND x95 1
 LO BOUND x96 0
 UP BOUND x96 1
 LO BOUND x97 0
 UP BOUND x97 1
 LO BOUND x98 0
 UP BOUND x98 1
 LO BOUND x99 0
 UP BOUND x99 1
 LO BOUND x100 0
 UP BOUND x100 1
 LO BOUND x101 0
 UP BOUND x101 1
 LO BOUND x102 0
 UP BOUND x102 1
 LO BOUND x103 0
 UP BOUND x103 1
 LO BOUND x110 0
 UP BOUND x110 1
 LO BOUND x111 0
 UP BOUND x111 1
 LO BOUND x112 0
 UP BOUND x112 1
 LO BOUND x113 0
 UP BOUND x113 1
 LO BOUND x114 0
 UP BOUND x114 1
 LO BOUND x115 0
 UP BOUND x115 1
 LO BOUND x116 0
 UP BOUND x116 1
 LO BOUND x122 0
 UP BOUND x122 1
 LO BOUND x123 0
 UP BOUND x123 1
 LO BOUND x124 0
 UP BOUND x124 1
 LO BOUND x125 0
 UP BOUND x125 1
 LO BOUND x126 0
 UP BOUND x126 1
 LO BOUND x127 0
 UP BOUND x127 0.013572580226505078
 LO BOUND x128 0
 UP BOUND x128 0.043504425116375173
 LO BOUND x129 0
 UP BOUND x129 0.011365926258045406
 LO BOUND x130 0
 UP BOUND x130 0.076160969675125881
 LO BOUND x131 0
 UP BOUND x131 0.020325283611456482
ENDATA
