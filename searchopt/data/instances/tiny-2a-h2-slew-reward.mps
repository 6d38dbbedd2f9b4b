* Source:     Pyomo MPS Writer
* Format:     Free MPS
*
NAME searchopt_joint
OBJSENSE
 MAX
ROWS
 N  x183
 E  c_e_x184_
 E  c_e_x185_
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
 E  c_e_x206_
 L  c_u_x207_
 E  c_e_x208_
 L  c_u_x209_
 E  c_e_x210_
 L  c_u_x211_
 E  c_e_x212_
 L  c_u_x213_
 E  c_e_x214_
 L  c_u_x215_
 E  c_e_x216_
 L  c_u_x217_
 E  c_e_x218_
 L  c_u_x219_
 E  c_e_x220_
 L  c_u_x221_
 E  c_e_x222_
 L  c_u_x223_
 E  c_e_x224_
 L  c_u_x225_
 E  c_e_x226_
 L  c_u_x227_
 E  c_e_x228_
 L  c_u_x229_
 E  c_e_x230_
 L  c_u_x231_
 E  c_e_x232_
 L  c_u_x233_
 E  c_e_x234_
 L  c_u_x235_
 E  c_e_x236_
 L  c_u_x237_
 E  c_e_x238_
 L  c_u_x239_
 E  c_e_x240_
 L  c_u_x241_
 E  c_e_x242_
 L  c_u_x243_
 E  c_e_x244_
 L  c_u_x245_
 E  c_e_x246_
 L  c_u_x247_
 E  c_e_x248_
 L  c_u_x249_
 E  c_e_x250_
 L  c_u_x251_
 E  c_e_x252_
 L  c_u_x253_
 E  c_e_x254_
 L  c_u_x255_
 E  c_e_x256_
 L  c_u_x257_
 E  c_e_x258_
 L  c_u_x259_
 E  c_e_x260_
 L  c_u_x261_
 E  c_e_x262_
 L  c_u_x263_
 L  c_u_x264_
 L  c_u_x265_
 L  c_u_x266_
 L  c_u_x267_
 L  c_u_x268_
 L  c_u_x269_
 L  c_u_x270_
 L  c_u_x271_
 L  c_u_x272_
 L  c_u_x273_
 L  c_u_x274_
 L  c_u_x275_
 L  c_u_x276_
 L  c_u_x277_
 L  c_u_x278_
 L  c_u_x279_
 L  c_u_x280_
 L  c_u_x281_
 L  c_u_x282_
 L  c_u_x283_
 L  c_u_x284_
 L  c_u_x285_
 L  c_u_x286_
 L  c_u_x287_
 L  c_u_x288_
 L  c_u_x289_
 L  c_u_x290_
 L  c_u_x291_
 L  c_u_x292_
 L  c_u_x293_
 L  c_u_x294_
 L  c_u_x295_
 L  c_u_x296_
 L  c_u_x297_
 L  c_u_x298_
 L  c_u_x299_
 L  c_u_x300_
 L  c_u_x301_
 L  c_u_x302_
 L  c_u_x303_
 L  c_u_x304_
 L  c_u_x305_
 L  c_u_x306_
 L  c_u_x307_
 L  c_u_x308_
 L  c_u_x309_
 L  c_u_x310_
 L  c_u_x311_
 L  c_u_x312_
 L  c_u_x313_
 L  c_u_x314_
 L  c_u_x315_
 L  c_u_x316_
 L  c_u_x317_
 L  c_u_x318_
 L  c_u_x319_
 L  c_u_x320_
 L  c_u_x321_
 L  c_u_x322_
 L  c_u_x323_
 L  c_u_x324_
 L  c_u_x325_
 L  c_u_x326_
 L  c_u_x327_
 L  c_u_x328_
 L  c_u_x329_
 L  c_u_x330_
 L  c_u_x331_
 L  c_u_x332_
 L  c_u_x333_
 L  c_u_x334_
 L  c_u_x335_
 L  c_u_x336_
 L  c_u_x337_
 L  c_u_x338_
 L  c_u_x339_
 L  c_u_x340_
 L  c_u_x341_
 L  c_u_x342_
 L  c_u_x343_
 L  c_u_x344_
 L  c_u_x345_
 L  c_u_x346_
 L  c_u_x347_
 L  c_u_x348_
 L  c_u_x349_
 L  c_u_x350_
 L  c_u_x351_
 L  c_u_x352_
 L  c_u_x353_
 L  c_u_x354_
 L  c_u_x355_
 L  c_u_x356_
 L  c_u_x357_
 L  c_u_x358_
 L  c_u_x359_
 L  c_u_x360_
 L  c_u_x361_
 L  c_u_x362_
 L  c_u_x363_
 L  c_u_x364_
 L  c_u_x365_
 L  c_u_x366_
 L  c_u_x367_
 L  c_u_x368_
 L  c_u_x369_
 L  c_u_x370_
 L  c_u_x371_
 L  c_u_x372_
 L  c_u_x373_
 L  c_u_x374_
 L  c_u_x375_
 L  c_u_x376_
 L  c_u_x377_
 L  c_u_x378_
 L  c_u_x379_
 L  c_u_x380_
 L  c_u_x381_
 L  c_u_x382_
 L  c_u_x383_
 L  c_u_x384_
 L  c_u_x385_
 L  c_u_x386_
 L  c_u_x387_
 L  c_u_x388_
 L  c_u_x389_
 L  c_u_x390_
 L  c_u_x391_
 L  c_u_x392_
 L  c_u_x393_
 L  c_u_x394_
 L  c_u_x395_
 L  c_u_x396_
 L  c_u_x397_
 L  c_u_x398_
 L  c_u_x399_
 L  c_u_x400_
 L  c_u_x401_
 L  c_u_x402_
 L  c_u_x403_
 L  c_u_x404_
 L  c_u_x405_
 L  c_u_x406_
 L  c_u_x407_
 L  c_u_x408_
 L  c_u_x409_
 L  c_u_x410_
 L  c_u_x411_
 L  c_u_x412_
 L  c_u_x413_
 L  c_u_x414_
 L  c_u_x415_
 L  c_u_x416_
 L  c_u_x417_
 L  c_u_x418_
 L  c_u_x419_
 L  c_u_x420_
 L  c_u_x421_
 L  c_u_x422_
 L  c_u_x423_
 L  c_u_x424_
 L  c_u_x425_
 L  c_u_x426_
 L  c_u_x427_
 L  c_u_x428_
 L  c_u_x429_
 L  c_u_x430_
 L  c_u_x431_
 L  c_u_x432_
COLUMNS
     x4 c_e_x188_ -1
     x4 c_u_x272_ -1
     x4 c_u_x273_ 1
     x4 c_u_x274_ 1
     x4 c_u_x277_ 1
     x4 c_u_x279_ 1
     x4 c_u_x280_ 1
     x4 c_u_x289_ 1
     x4 c_u_x314_ 1
     x5 c_e_x188_ -1
     x5 c_u_x271_ -1
     x5 c_u_x275_ 1
     x5 c_u_x277_ 1
     x5 c_u_x278_ 1
     x6 c_e_x188_ -1
     x6 c_u_x272_ -1
     x6 c_u_x276_ 1
     x6 c_u_x277_ 1
     x6 c_u_x278_ 1
     x7 c_e_x190_ -1
     x7 c_u_x269_ -1
     x7 c_u_x277_ 1
     x7 c_u_x281_ 1
     x7 c_u_x286_ 1
     x7 c_u_x287_ 1
     x7 c_u_x288_ 1
     x7 c_u_x311_ 1
     x7 c_u_x312_ 1
     x7 c_u_x313_ 1
     x8 c_e_x190_ -1
     x8 c_u_x272_ -1
     x8 c_u_x278_ 1
     x8 c_u_x282_ 1
     x8 c_u_x285_ 1
     x8 c_u_x287_ 1
     x8 c_u_x288_ 1
     x8 c_u_x295_ 1
     x8 c_u_x301_ 1
     x8 c_u_x310_ 1
     x8 c_u_x312_ 1
     x8 c_u_x313_ 1
     x8 c_u_x320_ 1
     x8 c_u_x326_ 1
     x9 c_e_x190_ -1
     x9 c_u_x271_ -1
     x9 c_u_x279_ 1
     x9 c_u_x283_ 1
     x9 c_u_x285_ 1
     x9 c_u_x286_ 1
     x9 c_u_x310_ 1
     x9 c_u_x311_ 1
     x10 c_e_x190_ -1
     x10 c_u_x272_ -1
     x10 c_u_x280_ 1
     x10 c_u_x284_ 1
     x10 c_u_x285_ 1
     x10 c_u_x286_ 1
     x10 c_u_x310_ 1
     x10 c_u_x311_ 1
     x11 c_e_x192_ -1
     x11 c_u_x269_ -1
     x11 c_u_x285_ 1
     x11 c_u_x289_ 1
     x11 c_u_x290_ 1
     x11 c_u_x293_ 1
     x11 c_u_x294_ 1
     x12 c_e_x192_ -1
     x12 c_u_x272_ -1
     x12 c_u_x286_ 1
     x12 c_u_x291_ 1
     x12 c_u_x292_ 1
     x12 c_u_x293_ 1
     x12 c_u_x294_ 1
     x12 c_u_x297_ 1
     x12 c_u_x300_ 1
     x12 c_u_x308_ 1
     x12 c_u_x309_ 1
     x13 c_e_x192_ -1
     x13 c_u_x271_ -1
     x13 c_u_x287_ 1
     x13 c_u_x292_ 1
     x13 c_u_x300_ 1
     x13 c_u_x308_ 1
     x14 c_e_x192_ -1
     x14 c_u_x272_ -1
     x14 c_u_x288_ 1
     x14 c_u_x292_ 1
     x14 c_u_x300_ 1
     x15 c_e_x194_ -1
     x15 c_u_x269_ -1
     x15 c_u_x292_ 1
     x15 c_u_x295_ 1
     x15 c_u_x299_ 1
     x15 c_u_x306_ 1
     x16 c_e_x194_ -1
     x16 c_u_x271_ -1
     x16 c_u_x293_ 1
     x16 c_u_x296_ 1
     x16 c_u_x299_ 1
     x16 c_u_x306_ 1
     x16 c_u_x307_ 1
     x17 c_e_x194_ -1
     x17 c_u_x272_ -1
     x17 c_u_x294_ 1
     x17 c_u_x296_ 1
     x17 c_u_x299_ 1
     x17 c_u_x306_ 1
     x17 c_u_x307_ 1
     x18 c_e_x196_ -1
     x18 c_u_x269_ -1
     x18 c_u_x296_ 1
     x18 c_u_x297_ 1
     x18 c_u_x298_ 1
     x18 c_u_x304_ 1
     x18 c_u_x305_ 1
     x19 c_e_x198_ -1
     x19 c_u_x268_ -1
     x19 c_u_x298_ 1
     x19 c_u_x299_ 1
     x19 c_u_x300_ 1
     x19 c_u_x301_ 1
     x19 c_u_x302_ 1
     x20 c_e_x198_ -1
     x20 c_u_x269_ -1
     x20 c_u_x302_ 1
     x20 c_u_x303_ 1
     x21 c_e_x200_ -1
     x21 c_u_x265_ -1
     x21 c_u_x302_ 1
     x21 c_u_x304_ 1
     x21 c_u_x306_ 1
     x21 c_u_x308_ 1
     x22 c_e_x200_ -1
     x22 c_u_x268_ -1
     x22 c_u_x303_ 1
     x22 c_u_x305_ 1
     x22 c_u_x307_ 1
     x22 c_u_x309_ 1
     x23 c_e_x202_ -1
     x23 c_u_x269_ -1
     x23 c_u_x310_ 1
     x23 c_u_x314_ 1
     x23 c_u_x315_ 1
     x23 c_u_x318_ 1
     x23 c_u_x319_ 1
     x24 c_e_x202_ -1
     x24 c_u_x272_ -1
     x24 c_u_x311_ 1
     x24 c_u_x316_ 1
     x24 c_u_x317_ 1
     x24 c_u_x318_ 1
     x24 c_u_x319_ 1
     x24 c_u_x322_ 1
     x24 c_u_x325_ 1
     x25 c_e_x202_ -1
     x25 c_u_x271_ -1
     x25 c_u_x312_ 1
     x25 c_u_x317_ 1
     x25 c_u_x325_ 1
     x26 c_e_x202_ -1
     x26 c_u_x272_ -1
     x26 c_u_x313_ 1
     x26 c_u_x317_ 1
     x26 c_u_x325_ 1
     x27 c_e_x204_ -1
     x27 c_u_x269_ -1
     x27 c_u_x317_ 1
     x27 c_u_x320_ 1
     x27 c_u_x324_ 1
     x28 c_e_x204_ -1
     x28 c_u_x271_ -1
     x28 c_u_x318_ 1
     x28 c_u_x321_ 1
     x28 c_u_x324_ 1
     x29 c_e_x204_ -1
     x29 c_u_x272_ -1
     x29 c_u_x319_ 1
     x29 c_u_x321_ 1
     x29 c_u_x324_ 1
     x30 c_e_x206_ -1
     x30 c_u_x269_ -1
     x30 c_u_x321_ 1
     x30 c_u_x322_ 1
     x30 c_u_x323_ 1
     x31 c_e_x208_ -1
     x31 c_u_x268_ -1
     x31 c_u_x323_ 1
     x31 c_u_x324_ 1
     x31 c_u_x325_ 1
     x31 c_u_x326_ 1
     x32 c_e_x208_ -1
     x32 c_u_x269_ -1
     x36 c_e_x212_ -1
     x36 c_u_x266_ -1
     x36 c_u_x327_ 1
     x36 c_u_x330_ 1
     x36 c_u_x335_ 1
     x36 c_u_x336_ 1
     x36 c_u_x341_ 1
     x37 c_e_x212_ -1
     x37 c_u_x272_ -1
     x37 c_u_x328_ 1
     x37 c_u_x329_ 1
     x37 c_u_x330_ 1
     x37 c_u_x335_ 1
     x37 c_u_x341_ 1
     x38 c_e_x214_ -1
     x38 c_u_x266_ -1
     x38 c_u_x329_ 1
     x38 c_u_x331_ 1
     x38 c_u_x333_ 1
     x38 c_u_x334_ 1
     x38 c_u_x340_ 1
     x39 c_e_x214_ -1
     x39 c_u_x269_ -1
     x39 c_u_x330_ 1
     x39 c_u_x332_ 1
     x39 c_u_x333_ 1
     x39 c_u_x340_ 1
     x40 c_e_x216_ -1
     x40 c_u_x268_ -1
     x40 c_u_x333_ 1
     x40 c_u_x335_ 1
     x40 c_u_x337_ 1
     x41 c_e_x216_ -1
     x41 c_u_x269_ -1
     x41 c_u_x334_ 1
     x41 c_u_x336_ 1
     x41 c_u_x338_ 1
     x41 c_u_x339_ 1
     x42 c_e_x218_ -1
     x42 c_u_x268_ -1
     x42 c_u_x339_ 1
     x42 c_u_x340_ 1
     x42 c_u_x341_ 1
     x42 c_u_x342_ 1
     x43 c_e_x220_ -1
     x43 c_u_x268_ -1
     x43 c_u_x344_ 1
     x44 c_e_x222_ -1
     x44 c_u_x265_ -1
     x44 c_u_x343_ 1
     x44 c_u_x344_ 1
     x44 c_u_x345_ 1
     x44 c_u_x347_ 1
     x44 c_u_x353_ 1
     x44 c_u_x354_ 1
     x44 c_u_x355_ 1
     x44 c_u_x364_ 1
     x44 c_u_x365_ 1
     x45 c_e_x222_ -1
     x45 c_u_x268_ -1
     x45 c_u_x347_ 1
     x45 c_u_x354_ 1
     x45 c_u_x355_ 1
     x45 c_u_x364_ 1
     x46 c_e_x224_ -1
     x46 c_u_x268_ -1
     x46 c_u_x345_ 1
     x46 c_u_x346_ 1
     x46 c_u_x350_ 1
     x46 c_u_x351_ 1
     x46 c_u_x352_ 1
     x46 c_u_x361_ 1
     x46 c_u_x362_ 1
     x46 c_u_x363_ 1
     x47 c_e_x226_ -1
     x47 c_u_x269_ -1
     x47 c_u_x346_ 1
     x47 c_u_x347_ 1
     x47 c_u_x348_ 1
     x47 c_u_x349_ 1
     x47 c_u_x360_ 1
     x48 c_e_x228_ -1
     x48 c_u_x269_ -1
     x48 c_u_x350_ 1
     x48 c_u_x353_ 1
     x48 c_u_x357_ 1
     x48 c_u_x358_ 1
     x48 c_u_x359_ 1
     x49 c_e_x228_ -1
     x49 c_u_x271_ -1
     x49 c_u_x348_ 1
     x49 c_u_x351_ 1
     x49 c_u_x354_ 1
     x49 c_u_x356_ 1
     x49 c_u_x357_ 1
     x50 c_e_x228_ -1
     x50 c_u_x272_ -1
     x50 c_u_x349_ 1
     x50 c_u_x352_ 1
     x50 c_u_x355_ 1
     x50 c_u_x356_ 1
     x50 c_u_x357_ 1
     x51 c_e_x230_ -1
     x51 c_u_x269_ -1
     x51 c_u_x356_ 1
     x52 c_e_x230_ -1
     x52 c_u_x272_ -1
     x52 c_u_x357_ 1
     x52 c_u_x360_ 1
     x52 c_u_x361_ 1
     x52 c_u_x364_ 1
     x53 c_e_x230_ -1
     x53 c_u_x271_ -1
     x53 c_u_x358_ 1
     x53 c_u_x362_ 1
     x53 c_u_x365_ 1
     x54 c_e_x230_ -1
     x54 c_u_x272_ -1
     x54 c_u_x359_ 1
     x54 c_u_x363_ 1
     x55 c_e_x232_ -1
     x55 c_u_x268_ -1
     x55 c_u_x366_ 1
     x55 c_u_x369_ 1
     x55 c_u_x370_ 1
     x55 c_u_x377_ 1
     x55 c_u_x378_ 1
     x55 c_u_x387_ 1
     x56 c_e_x234_ -1
     x56 c_u_x268_ -1
     x56 c_u_x367_ 1
     x56 c_u_x368_ 1
     x56 c_u_x374_ 1
     x56 c_u_x375_ 1
     x56 c_u_x376_ 1
     x56 c_u_x384_ 1
     x56 c_u_x385_ 1
     x56 c_u_x386_ 1
     x56 c_u_x409_ 1
     x57 c_e_x234_ -1
     x57 c_u_x269_ -1
     x57 c_u_x366_ 1
     x57 c_u_x368_ 1
     x58 c_e_x236_ -1
     x58 c_u_x269_ -1
     x58 c_u_x367_ 1
     x58 c_u_x369_ 1
     x58 c_u_x372_ 1
     x58 c_u_x373_ 1
     x58 c_u_x383_ 1
     x59 c_e_x236_ -1
     x59 c_u_x271_ -1
     x59 c_u_x368_ 1
     x59 c_u_x370_ 1
     x59 c_u_x371_ 1
     x60 c_e_x238_ -1
     x60 c_u_x269_ -1
     x60 c_u_x371_ 1
     x60 c_u_x374_ 1
     x60 c_u_x380_ 1
     x60 c_u_x381_ 1
     x60 c_u_x382_ 1
     x60 c_u_x408_ 1
     x60 c_u_x414_ 1
     x61 c_e_x238_ -1
     x61 c_u_x271_ -1
     x61 c_u_x372_ 1
     x61 c_u_x375_ 1
     x61 c_u_x377_ 1
     x61 c_u_x379_ 1
     x61 c_u_x380_ 1
     x62 c_e_x238_ -1
     x62 c_u_x272_ -1
     x62 c_u_x373_ 1
     x62 c_u_x376_ 1
     x62 c_u_x378_ 1
     x62 c_u_x379_ 1
     x62 c_u_x380_ 1
     x63 c_e_x240_ -1
     x63 c_u_x269_ -1
     x63 c_u_x379_ 1
     x63 c_u_x389_ 1
     x63 c_u_x390_ 1
     x63 c_u_x405_ 1
     x63 c_u_x406_ 1
     x63 c_u_x407_ 1
     x63 c_u_x413_ 1
     x64 c_e_x240_ -1
     x64 c_u_x272_ -1
     x64 c_u_x380_ 1
     x64 c_u_x383_ 1
     x64 c_u_x384_ 1
     x64 c_u_x387_ 1
     x64 c_u_x388_ 1
     x64 c_u_x389_ 1
     x64 c_u_x390_ 1
     x64 c_u_x394_ 1
     x64 c_u_x402_ 1
     x64 c_u_x403_ 1
     x64 c_u_x404_ 1
     x64 c_u_x406_ 1
     x64 c_u_x407_ 1
     x64 c_u_x413_ 1
     x65 c_e_x240_ -1
     x65 c_u_x271_ -1
     x65 c_u_x381_ 1
     x65 c_u_x385_ 1
     x65 c_u_x388_ 1
     x65 c_u_x402_ 1
     x65 c_u_x404_ 1
     x65 c_u_x405_ 1
     x65 c_u_x413_ 1
     x66 c_e_x240_ -1
     x66 c_u_x272_ -1
     x66 c_u_x382_ 1
     x66 c_u_x386_ 1
     x66 c_u_x388_ 1
     x66 c_u_x404_ 1
     x66 c_u_x405_ 1
     x67 c_e_x242_ -1
     x67 c_u_x269_ -1
     x67 c_u_x388_ 1
     x67 c_u_x392_ 1
     x67 c_u_x393_ 1
     x67 c_u_x400_ 1
     x68 c_e_x242_ -1
     x68 c_u_x271_ -1
     x68 c_u_x389_ 1
     x68 c_u_x391_ 1
     x68 c_u_x400_ 1
     x68 c_u_x401_ 1
     x69 c_e_x242_ -1
     x69 c_u_x272_ -1
     x69 c_u_x390_ 1
     x69 c_u_x391_ 1
     x69 c_u_x400_ 1
     x69 c_u_x401_ 1
     x70 c_e_x244_ -1
     x70 c_u_x269_ -1
     x70 c_u_x391_ 1
     x70 c_u_x394_ 1
     x70 c_u_x398_ 1
     x70 c_u_x399_ 1
     x71 c_e_x244_ -1
     x71 c_u_x271_ -1
     x71 c_u_x392_ 1
     x71 c_u_x395_ 1
     x71 c_u_x398_ 1
     x71 c_u_x399_ 1
     x72 c_e_x244_ -1
     x72 c_u_x272_ -1
     x72 c_u_x393_ 1
     x72 c_u_x395_ 1
     x72 c_u_x398_ 1
     x72 c_u_x399_ 1
     x73 c_e_x246_ -1
     x73 c_u_x269_ -1
     x73 c_u_x395_ 1
     x73 c_u_x396_ 1
     x73 c_u_x397_ 1
     x74 c_e_x248_ -1
     x74 c_u_x265_ -1
     x74 c_u_x396_ 1
     x74 c_u_x398_ 1
     x74 c_u_x400_ 1
     x74 c_u_x402_ 1
     x75 c_e_x248_ -1
     x75 c_u_x268_ -1
     x75 c_u_x397_ 1
     x75 c_u_x399_ 1
     x75 c_u_x401_ 1
     x75 c_u_x403_ 1
     x76 c_e_x250_ -1
     x76 c_u_x269_ -1
     x76 c_u_x404_ 1
     x76 c_u_x410_ 1
     x76 c_u_x411_ 1
     x76 c_u_x412_ 1
     x77 c_e_x250_ -1
     x77 c_u_x272_ -1
     x77 c_u_x405_ 1
     x77 c_u_x408_ 1
     x77 c_u_x409_ 1
     x77 c_u_x410_ 1
     x77 c_u_x411_ 1
     x77 c_u_x412_ 1
     x78 c_e_x250_ -1
     x78 c_u_x271_ -1
     x78 c_u_x406_ 1
     x78 c_u_x410_ 1
     x79 c_e_x250_ -1
     x79 c_u_x272_ -1
     x79 c_u_x407_ 1
     x79 c_u_x410_ 1
     x80 c_e_x252_ -1
     x80 c_u_x267_ -1
     x80 c_u_x410_ 1
     x80 c_u_x413_ 1
     x80 c_u_x414_ 1
     x81 c_e_x252_ -1
     x81 c_u_x271_ -1
     x81 c_u_x411_ 1
     x82 c_e_x252_ -1
     x82 c_u_x272_ -1
     x82 c_u_x412_ 1
     x83 c_e_x254_ -1
     x83 c_u_x268_ -1
     x83 c_u_x415_ 1
     x83 c_u_x419_ 1
     x83 c_u_x420_ 1
     x83 c_u_x423_ 1
     x83 c_u_x432_ 1
     x84 c_e_x256_ -1
     x84 c_u_x268_ -1
     x84 c_u_x417_ 1
     x84 c_u_x418_ 1
     x84 c_u_x422_ 1
     x84 c_u_x429_ 1
     x84 c_u_x430_ 1
     x84 c_u_x431_ 1
     x85 c_e_x256_ -1
     x85 c_u_x269_ -1
     x85 c_u_x415_ 1
     x85 c_u_x417_ 1
     x85 c_u_x422_ 1
     x85 c_u_x430_ 1
     x86 c_e_x258_ -1
     x86 c_u_x266_ -1
     x86 c_u_x416_ 1
     x86 c_u_x417_ 1
     x86 c_u_x419_ 1
     x86 c_u_x427_ 1
     x86 c_u_x428_ 1
     x87 c_e_x258_ -1
     x87 c_u_x269_ -1
     x87 c_u_x418_ 1
     x87 c_u_x420_ 1
     x87 c_u_x421_ 1
     x87 c_u_x426_ 1
     x87 c_u_x427_ 1
     x88 c_e_x260_ -1
     x88 c_u_x266_ -1
     x88 c_u_x421_ 1
     x88 c_u_x422_ 1
     x88 c_u_x423_ 1
     x88 c_u_x424_ 1
     x88 c_u_x425_ 1
     x89 c_e_x262_ -1
     x89 c_u_x266_ -1
     x89 c_u_x426_ 1
     x89 c_u_x429_ 1
     x90 c_e_x262_ -1
     x90 c_u_x267_ -1
     x90 c_u_x424_ 1
     x90 c_u_x427_ 1
     x90 c_u_x430_ 1
     x90 c_u_x432_ 1
     x91 c_e_x262_ -1
     x91 c_u_x272_ -1
     x91 c_u_x425_ 1
     x91 c_u_x428_ 1
     x91 c_u_x431_ 1
     x92 c_e_x184_ 1
     x92 c_u_x187_ -1
     x92 c_u_x189_ -1
     x92 c_u_x191_ -1
     x92 c_u_x193_ -1
     x92 c_u_x195_ -1
     x92 c_u_x197_ -1
     x92 c_u_x199_ -1
     x92 c_u_x201_ -1
     x92 c_u_x264_ -1
     x92 c_u_x270_ -1
     x93 c_e_x184_ 1
     x93 c_u_x187_ -1
     x93 c_u_x189_ -1
     x93 c_u_x191_ -1
     x93 c_u_x203_ -1
     x93 c_u_x205_ -1
     x93 c_u_x207_ -1
     x93 c_u_x209_ -1
     x93 c_u_x270_ -1
     x94 c_e_x184_ 1
     x94 c_u_x211_ -1
     x94 c_u_x213_ -1
     x94 c_u_x215_ -1
     x94 c_u_x217_ -1
     x94 c_u_x219_ -1
     x95 c_e_x185_ 1
     x95 c_u_x221_ -1
     x95 c_u_x223_ -1
     x95 c_u_x225_ -1
     x95 c_u_x227_ -1
     x95 c_u_x229_ -1
     x95 c_u_x231_ -1
     x95 c_u_x264_ -1
     x95 c_u_x270_ -1
     x96 c_e_x185_ 1
     x96 c_u_x233_ -1
     x96 c_u_x235_ -1
     x96 c_u_x237_ -1
     x96 c_u_x239_ -1
     x96 c_u_x241_ -1
     x96 c_u_x243_ -1
     x96 c_u_x245_ -1
     x96 c_u_x247_ -1
     x96 c_u_x249_ -1
     x96 c_u_x264_ -1
     x96 c_u_x270_ -1
     x97 c_e_x185_ 1
     x97 c_u_x233_ -1
     x97 c_u_x235_ -1
     x97 c_u_x237_ -1
     x97 c_u_x239_ -1
     x97 c_u_x241_ -1
     x97 c_u_x251_ -1
     x97 c_u_x253_ -1
     x97 c_u_x270_ -1
     x98 c_e_x185_ 1
     x98 c_u_x255_ -1
     x98 c_u_x257_ -1
     x98 c_u_x259_ -1
     x98 c_u_x261_ -1
     x98 c_u_x263_ -1
     x99 c_e_x186_ 1
     x99 c_u_x187_ 1
     x99 c_u_x273_ -1
     x100 c_e_x188_ 1
     x100 c_u_x189_ 1
     x100 c_u_x281_ -1
     x100 c_u_x282_ -1
     x100 c_u_x283_ -1
     x100 c_u_x284_ -1
     x100 c_u_x290_ -1
     x100 c_u_x291_ -1
     x100 c_u_x315_ -1
     x100 c_u_x316_ -1
     x101 c_e_x190_ 1
     x101 c_u_x191_ 1
     x101 c_u_x289_ -1
     x101 c_u_x290_ -1
     x101 c_u_x291_ -1
     x101 c_u_x314_ -1
     x101 c_u_x315_ -1
     x101 c_u_x316_ -1
     x102 c_e_x192_ 1
     x102 c_u_x193_ 1
     x102 c_u_x295_ -1
     x102 c_u_x301_ -1
     x103 c_e_x194_ 1
     x103 c_u_x195_ 1
     x103 c_u_x297_ -1
     x103 c_u_x300_ -1
     x103 c_u_x301_ -1
     x103 c_u_x308_ -1
     x103 c_u_x309_ -1
     x104 c_e_x196_ 1
     x104 c_u_x197_ 1
     x104 c_u_x299_ -1
     x104 c_u_x300_ -1
     x104 c_u_x301_ -1
     x104 c_u_x306_ -1
     x104 c_u_x307_ -1
     x104 c_u_x308_ -1
     x104 c_u_x309_ -1
     x105 c_e_x198_ 1
     x105 c_u_x199_ 1
     x105 c_u_x304_ -1
     x105 c_u_x305_ -1
     x105 c_u_x306_ -1
     x105 c_u_x307_ -1
     x105 c_u_x308_ -1
     x105 c_u_x309_ -1
     x106 c_e_x200_ 1
     x106 c_u_x201_ 1
     x107 c_e_x202_ 1
     x107 c_u_x203_ 1
     x107 c_u_x320_ -1
     x107 c_u_x326_ -1
     x108 c_e_x204_ 1
     x108 c_u_x205_ 1
     x108 c_u_x322_ -1
     x108 c_u_x325_ -1
     x108 c_u_x326_ -1
     x109 c_e_x206_ 1
     x109 c_u_x207_ 1
     x109 c_u_x324_ -1
     x109 c_u_x325_ -1
     x109 c_u_x326_ -1
     x110 c_e_x208_ 1
     x110 c_u_x209_ 1
     x111 c_e_x210_ 1
     x111 c_u_x211_ 1
     x112 c_e_x212_ 1
     x112 c_u_x213_ 1
     x112 c_u_x331_ -1
     x112 c_u_x332_ -1
     x112 c_u_x337_ -1
     x112 c_u_x338_ -1
     x112 c_u_x342_ -1
     x113 c_e_x214_ 1
     x113 c_u_x215_ 1
     x113 c_u_x335_ -1
     x113 c_u_x336_ -1
     x113 c_u_x337_ -1
     x113 c_u_x338_ -1
     x113 c_u_x341_ -1
     x113 c_u_x342_ -1
     x114 c_e_x216_ 1
     x114 c_u_x217_ 1
     x114 c_u_x340_ -1
     x114 c_u_x341_ -1
     x114 c_u_x342_ -1
     x115 c_e_x218_ 1
     x115 c_u_x219_ 1
     x116 c_e_x220_ 1
     x116 c_u_x221_ 1
     x116 c_u_x343_ -1
     x117 c_e_x222_ 1
     x117 c_u_x223_ 1
     x118 c_e_x224_ 1
     x118 c_u_x225_ 1
     x118 c_u_x347_ -1
     x118 c_u_x353_ -1
     x118 c_u_x354_ -1
     x118 c_u_x355_ -1
     x118 c_u_x364_ -1
     x118 c_u_x365_ -1
     x119 c_e_x226_ 1
     x119 c_u_x227_ 1
     x119 c_u_x350_ -1
     x119 c_u_x351_ -1
     x119 c_u_x352_ -1
     x119 c_u_x353_ -1
     x119 c_u_x354_ -1
     x119 c_u_x355_ -1
     x119 c_u_x361_ -1
     x119 c_u_x362_ -1
     x119 c_u_x363_ -1
     x119 c_u_x364_ -1
     x119 c_u_x365_ -1
     x120 c_e_x228_ 1
     x120 c_u_x229_ 1
     x120 c_u_x360_ -1
     x120 c_u_x361_ -1
     x120 c_u_x362_ -1
     x120 c_u_x363_ -1
     x120 c_u_x364_ -1
     x120 c_u_x365_ -1
     x121 c_e_x230_ 1
     x121 c_u_x231_ 1
     x122 c_e_x232_ 1
     x122 c_u_x233_ 1
     x123 c_e_x234_ 1
     x123 c_u_x235_ 1
     x123 c_u_x369_ -1
     x123 c_u_x370_ -1
     x123 c_u_x377_ -1
     x123 c_u_x378_ -1
     x123 c_u_x387_ -1
     x124 c_e_x236_ 1
     x124 c_u_x237_ 1
     x124 c_u_x374_ -1
     x124 c_u_x375_ -1
     x124 c_u_x376_ -1
     x124 c_u_x377_ -1
     x124 c_u_x378_ -1
     x124 c_u_x384_ -1
     x124 c_u_x385_ -1
     x124 c_u_x386_ -1
     x124 c_u_x387_ -1
     x124 c_u_x409_ -1
     x125 c_e_x238_ 1
     x125 c_u_x239_ 1
     x125 c_u_x383_ -1
     x125 c_u_x384_ -1
     x125 c_u_x385_ -1
     x125 c_u_x386_ -1
     x125 c_u_x387_ -1
     x125 c_u_x409_ -1
     x126 c_e_x240_ 1
     x126 c_u_x241_ 1
     x126 c_u_x408_ -1
     x126 c_u_x409_ -1
     x126 c_u_x414_ -1
     x127 c_e_x242_ 1
     x127 c_u_x243_ 1
     x127 c_u_x394_ -1
     x127 c_u_x402_ -1
     x127 c_u_x403_ -1
     x128 c_e_x244_ 1
     x128 c_u_x245_ 1
     x128 c_u_x400_ -1
     x128 c_u_x401_ -1
     x128 c_u_x402_ -1
     x128 c_u_x403_ -1
     x129 c_e_x246_ 1
     x129 c_u_x247_ 1
     x129 c_u_x398_ -1
     x129 c_u_x399_ -1
     x129 c_u_x400_ -1
     x129 c_u_x401_ -1
     x129 c_u_x402_ -1
     x129 c_u_x403_ -1
     x130 c_e_x248_ 1
     x130 c_u_x249_ 1
     x131 c_e_x250_ 1
     x131 c_u_x251_ 1
     x131 c_u_x413_ -1
     x131 c_u_x414_ -1
     x132 c_e_x252_ 1
     x132 c_u_x253_ 1
     x133 c_e_x254_ 1
     x133 c_u_x255_ 1
     x133 c_u_x416_ -1
     x134 c_e_x256_ 1
     x134 c_u_x257_ 1
     x134 c_u_x416_ -1
     x134 c_u_x419_ -1
     x134 c_u_x420_ -1
     x134 c_u_x423_ -1
     x134 c_u_x432_ -1
     x135 c_e_x258_ 1
     x135 c_u_x259_ 1
     x135 c_u_x422_ -1
     x135 c_u_x423_ -1
     x135 c_u_x429_ -1
     x135 c_u_x430_ -1
     x135 c_u_x431_ -1
     x135 c_u_x432_ -1
     x136 c_e_x260_ 1
     x136 c_u_x261_ 1
     x136 c_u_x426_ -1
     x136 c_u_x427_ -1
     x136 c_u_x428_ -1
     x136 c_u_x429_ -1
     x136 c_u_x430_ -1
     x136 c_u_x431_ -1
     x136 c_u_x432_ -1
     x137 c_e_x262_ 1
     x137 c_u_x263_ 1
     x138 x183 0.01920771825964554
     x138 c_u_x264_ 1
     x138 c_u_x265_ 1
     x139 x183 0.0065980187865141244
     x139 c_u_x265_ 1
     x140 x183 0.014358476819941984
     x140 c_u_x266_ 1
     x141 x183 0.0049322620481550674
     x141 c_u_x266_ 1
     x142 x183 0.0016942750416174795
     x142 c_u_x266_ 1
     x143 x183 0.00058199825731515206
     x143 c_u_x266_ 1
     x144 x183 0.00019992147862516173
     x144 c_u_x266_ 1
     x145 x183 6.8674771983085178e-05
     x145 c_u_x266_ 1
     x146 x183 0.048695678952730276
     x146 c_u_x267_ 1
     x147 x183 0.016727390531711392
     x147 c_u_x267_ 1
     x148 x183 0.00099609446489290205
     x148 c_u_x268_ 1
     x149 x183 0.00034216713842133304
     x149 c_u_x268_ 1
     x150 x183 0.00011753739704600376
     x150 c_u_x268_ 1
     x151 x183 4.0375121258250584e-05
     x151 c_u_x268_ 1
     x152 x183 1.3869206376761967e-05
     x152 c_u_x268_ 1
     x153 x183 0.023205820893729433
     x153 c_u_x269_ 1
     x154 x183 0.0079714019199766378
     x154 c_u_x269_ 1
     x155 x183 0.0027382461004418763
     x155 c_u_x269_ 1
     x156 x183 0.00094061142341786668
     x156 c_u_x269_ 1
     x157 x183 0.00032310822965160493
     x157 c_u_x269_ 1
     x158 x183 0.00011099049561746076
     x158 c_u_x269_ 1
     x159 x183 3.8126203503676022e-05
     x159 c_u_x269_ 1
     x160 x183 1.3096683508952994e-05
     x160 c_u_x269_ 1
     x161 x183 4.4988250381956735e-06
     x161 c_u_x269_ 1
     x162 x183 1.5453856474778883e-06
     x162 c_u_x269_ 1
     x163 x183 5.3085345154664753e-07
     x163 c_u_x269_ 1
     x164 x183 1.8235279166653512e-07
     x164 c_u_x269_ 1
     x165 x183 0.013601919435050571
     x165 c_u_x270_ 1
     x165 c_u_x271_ 1
     x166 x183 0.0046723779863882394
     x166 c_u_x271_ 1
     x167 x183 0.0016050025992235453
     x167 c_u_x271_ 1
     x168 x183 0.00055133239455774777
     x168 c_u_x271_ 1
     x169 x183 0.00018938748724508665
     x169 c_u_x271_ 1
     x170 x183 6.5056254047577105e-05
     x170 c_u_x271_ 1
     x171 x183 2.2347390803204676e-05
     x171 c_u_x271_ 1
     x172 x183 7.6765236951074709e-06
     x172 c_u_x271_ 1
     x173 x183 2.6369528577401479e-06
     x173 c_u_x271_ 1
     x174 x183 0.047409489652269383
     x174 c_u_x272_ 1
     x175 x183 0.016285573286542624
     x175 c_u_x272_ 1
     x176 x183 0.0055942364960398861
     x176 c_u_x272_ 1
     x177 x183 0.0019216690393997517
     x177 c_u_x272_ 1
     x178 x183 0.000660110079293515
     x178 c_u_x272_ 1
     x179 x183 0.00022675357090677753
     x179 c_u_x272_ 1
     x180 x183 7.7891829759673409e-05
     x180 c_u_x272_ 1
     x181 x183 2.6756523035327423e-05
     x181 c_u_x272_ 1
     x182 x183 9.1910990812370527e-06
     x182 c_u_x272_ 1
RHS
     RHS c_e_x184_ 1
     RHS c_e_x185_ 1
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
     RHS c_e_x206_ 0
     RHS c_u_x207_ 0
     RHS c_e_x208_ 0
     RHS c_u_x209_ 0
     RHS c_e_x210_ 0
     RHS c_u_x211_ 0
     RHS c_e_x212_ 0
     RHS c_u_x213_ 0
     RHS c_e_x214_ 0
     RHS c_u_x215_ 0
     RHS c_e_x216_ 0
     RHS c_u_x217_ 0
     RHS c_e_x218_ 0
     RHS c_u_x219_ 0
     RHS c_e_x220_ 0
     RHS c_u_x221_ 0
     RHS c_e_x222_ 0
     RHS c_u_x223_ 0
     RHS c_e_x224_ 0
     RHS c_u_x225_ 0
     RHS c_e_x226_ 0
     RHS c_u_x227_ 0
     RHS c_e_x228_ 0
     RHS c_u_x229_ 0
     RHS c_e_x230_ 0
     RHS c_u_x231_ 0
     RHS c_e_x232_ 0
     RHS c_u_x233_ 0
     RHS c_e_x234_ 0
     RHS c_u_x235_ 0
     RHS c_e_x236_ 0
     RHS c_u_x237_ 0
     RHS c_e_x238_ 0
     RHS c_u_x239_ 0
     RHS c_e_x240_ 0
     RHS c_u_x241_ 0
     RHS c_e_x242_ 0
     RHS c_u_x243_ 0
     RHS c_e_x244_ 0
     RHS c_u_x245_ 0
     RHS c_e_x246_ 0
     RHS c_u_x247_ 0
     RHS c_e_x248_ 0
     RHS c_u_x249_ 0
     RHS c_e_x250_ 0
     RHS c_u_x251_ 0
     RHS c_e_x252_ 0
     RHS c_u_x253_ 0
     RHS c_e_x254_ 0
     RHS c_u_x255_ 0
     RHS c_e_x256_ 0
     RHS c_u_x257_ 0
     RHS c_e_x258_ 0
     RHS c_u_x259_ 0
     RHS c_e_x260_ 0
     RHS c_u_x261_ 0
     RHS c_e_x262_ 0
     RHS c_u_x263_ 0
     RHS c_u_x264_ 0
     RHS c_u_x265_ 0
     RHS c_u_x266_ 0
     RHS c_u_x267_ 0
     RHS c_u_x268_ 0
     RHS c_u_x269_ 0
     RHS c_u_x270_ 0
     RHS c_u_x271_ 0
     RHS c_u_x272_ 0
     RHS c_u_x273_ 0
     RHS c_u_x274_ 1
     RHS c_u_x275_ 1
     RHS c_u_x276_ 1
     RHS c_u_x277_ 1
     RHS c_u_x278_ 1
     RHS c_u_x279_ 1
     RHS c_u_x280_ 1
     RHS c_u_x281_ 1
     RHS c_u_x282_ 1
     RHS c_u_x283_ 1
     RHS c_u_x284_ 1
     RHS c_u_x285_ 1
     RHS c_u_x286_ 1
     RHS c_u_x287_ 1
     RHS c_u_x288_ 1
     RHS c_u_x289_ 1
     RHS c_u_x290_ 1
     RHS c_u_x291_ 1
     RHS c_u_x292_ 1
     RHS c_u_x293_ 1
     RHS c_u_x294_ 1
     RHS c_u_x295_ 1
     RHS c_u_x296_ 1
     RHS c_u_x297_ 1
     RHS c_u_x298_ 1
     RHS c_u_x299_ 1
     RHS c_u_x300_ 1
     RHS c_u_x301_ 1
     RHS c_u_x302_ 1
     RHS c_u_x303_ 1
     RHS c_u_x304_ 1
     RHS c_u_x305_ 1
     RHS c_u_x306_ 1
     RHS c_u_x307_ 1
     RHS c_u_x308_ 1
     RHS c_u_x309_ 1
     RHS c_u_x310_ 1
     RHS c_u_x311_ 1
     RHS c_u_x312_ 1
     RHS c_u_x313_ 1
     RHS c_u_x314_ 1
     RHS c_u_x315_ 1
     RHS c_u_x316_ 1
     RHS c_u_x317_ 1
     RHS c_u_x318_ 1
     RHS c_u_x319_ 1
     RHS c_u_x320_ 1
     RHS c_u_x321_ 1
     RHS c_u_x322_ 1
     RHS c_u_x323_ 1
     RHS c_u_x324_ 1
     RHS c_u_x325_ 1
     RHS c_u_x326_ 1
     RHS c_u_x327_ 1
     RHS c_u_x328_ 1
     RHS c_u_x329_ 1
     RHS c_u_x330_ 1
     RHS c_u_x331_ 1
     RHS c_u_x332_ 1
     RHS c_u_x333_ 1
     RHS c_u_x334_ 1
     RHS c_u_x335_ 1
     RHS c_u_x336_ 1
     RHS c_u_x337_ 1
     RHS c_u_x338_ 1
     RHS c_u_x339_ 1
     RHS c_u_x340_ 1
     RHS c_u_x341_ 1
     RHS c_u_x342_ 1
     RHS c_u_x343_ 0
     RHS c_u_x344_ 1
     RHS c_u_x345_ 1
     RHS c_u_x346_ 1
     RHS c_u_x347_ 1
     RHS c_u_x348_ 1
     RHS c_u_x349_ 1
     RHS c_u_x350_ 1
     RHS c_u_x351_ 1
     RHS c_u_x352_ 1
     RHS c_u_x353_ 1
     RHS c_u_x354_ 1
     RHS c_u_x355_ 1
     RHS c_u_x356_ 1
     RHS c_u_x357_ 1
     RHS c_u_x358_ 1
     RHS c_u_x359_ 1
     RHS c_u_x360_ 1
     RHS c_u_x361_ 1
     RHS c_u_x362_ 1
     RHS c_u_x363_ 1
     RHS c_u_x364_ 1
     RHS c_u_x365_ 1
     RHS c_u_x366_ 1
     RHS c_u_x367_ 1
     RHS c_u_x368_ 1
     RHS c_u_x369_ 1
     RHS c_u_x370_ 1
     RHS c_u_x371_ 1
     RHS c_u_x372_ 1
     RHS c_u_x373_ 1
     RHS c_u_x374_ 1
     RHS c_u_x375_ 1
     RHS c_u_x376_ 1
     RHS c_u_x377_ 1
     RHS c_u_x378_ 1
     RHS c_u_x379_ 1
     RHS c_u_x380_ 1
     RHS c_u_x381_ 1
     RHS c_u_x382_ 1
     RHS c_u_x383_ 1
     RHS c_u_x384_ 1
     RHS c_u_x385_ 1
     RHS c_u_x386_ 1
     RHS c_u_x387_ 1
     RHS c_u_x388_ 1
     RHS c_u_x389_ 1
     RHS c_u_x390_ 1
     RHS c_u_x391_ 1
     RHS c_u_x392_ 1
     RHS c_u_x393_ 1
     RHS c_u_x394_ 1
     RHS c_u_x395_ 1
     RHS c_u_x396_ 1
     RHS c_u_x397_ 1
     RHS c_u_x398_ 1
     RHS c_u_x399_ 1
     RHS c_u_x400_ 1
     RHS c_u_x401_ 1
     RHS c_u_x402_ 1
     RHS c_u_x403_ 1
     RHS c_u_x404_ 1
     RHS c_u_x405_ 1
     RHS c_u_x406_ 1
     RHS c_u_x407_ 1
     RHS c_u_x408_ 1
     RHS c_u_x409_ 1
     RHS c_u_x410_ 1
     RHS c_u_x411_ 1
     RHS c_u_x412_ 1
     RHS c_u_x413_ 1
     RHS c_u_x414_ 1
     RHS c_u_x415_ 1
     RHS c_u_x416_ 0
     RHS c_u_x417_ 1
     RHS c_u_x418_ 1
     RHS c_u_x419_ 1
     RHS c_u_x420_ 1
     RHS c_u_x421_ 1
     RHS c_u_x422_ 1
     RHS c_u_x423_ 1
     RHS c_u_x424_ 1
     RHS c_u_x425_ 1
     RHS c_u_x426_ 1
     RHS c_u_x427_ 1
     RHS c_u_x428_ 1
     RHS c_u_x429_ 1
     RHS c_u_x430_ 1
     RHS c_u_x431_ 1
     RHS c_u_x432_ 1
BOUNDS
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
 BV BOUND x77
 BV BOUND x78
 BV BOUND x79
 BV BOUND x80
 BV BOUND x81
 BV BOUND x82
 BV BOUND x83
 BV BOUND x84
 BV BOUND x85
 BV BOUND x86
 BV BOUND x87
 BV BOUND x88
 BV BOUND x89
 BV BOUND x90
 BV BOUND x91
 BV BOUND x92
 BV BOUND x93
 BV BOUND x94
 BV BOUND x95
 BV BOUND x96
 BV BOUND x97
 BV BOUND x98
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
 LO BOUND x104 0
 UP BOUND x104 1
 LO BOUND x105 0
 UP BOUND x105 1
 LO BOUND x106 0
 UP BOUND x106 1
 LO BOUND x107 0
 UP BOUND x107 1
 LO BOUND x108 0
 UP BOUND x108 1
 LO BOUND x109 0
 UP BOUND x109 1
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
 LO BOUND x117 0
 UP BOUND x117 1
 LO BOUND x118 0
 UP BOUND x118 1
 LO BOUND x119 0
 UP BOUND x119 1
 LO BOUND x120 0
 UP BOUND x120 1
 LO BOUND x121 0
 UP BOUND x121 1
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
 UP BOUND x127 1
 LO BOUND x128 0
 UP BOUND x128 1
 LO BOUND x129 0
 UP BOUND x129 1
 LO BOUND x130 0
 UP BOUND x130 1
 LO BOUND x131 0
 UP BOUND x131 1
 LO BOUND x132 0
 UP BOUND x132 1
 LO BOUND x133 0
 UP BOUND x133 1
 LO BOUND x134 0
 UP BOUND x134 1
 LO BOUND x135 0
 UP BOUND x135 1
 LO BOUND x136 0
 UP BOUND x136 1
 LO BOUND x137 0
 UP BOUND x137 1
 LO BOUND x138 0
 UP BOUND x138 1
 LO BOUND x139 0
 UP BOUND x139 1
 LO BOUND x140 0
 UP BOUND x140 1
 LO BOUND x141 0
 UP BOUND x141 1
 LO BOUND x142 0
 UP BOUND x142 1
 LO BOUND x143 0
 UP BOUND x143 1
 LO BOUND x144 0
 UP BOUND x144 1
 LO BOUND x145 0
 UP BOUND x145 1
 LO BOUND x146 0
 UP BOUND x146 1
 LO BOUND x147 0
 UP BOUND x147 1
 LO BOUND x148 0
 UP BOUND x148 1
 LO BOUND x149 0
 UP BOUND x149 1
 LO BOUND x150 0
 UP BOUND x150 1
 LO BOUND x151 0
 UP BOUND x151 1
 LO BOUND x152 0
 UP BOUND x152 1
 LO BOUND x153 0
 UP BOUND x153 1
 LO BOUND x154 0
 UP BOUND x154 1
 LO BOUND x155 0
 UP BOUND x155 1
 LO BOUND x156 0
 UP BOUND x156 1
 LO BOUND x157 0
 UP BOUND x157 1
 LO BOUND x158 0
 UP BOUND x158 1
 LO BOUND x159 0
 UP BOUND x159 1
 LO BOUND x160 0
 UP BOUND x160 1
 LO BOUND x161 0
 UP BOUND x161 1
 LO BOUND x162 0
 UP BOUND x162 1
 LO BOUND x163 0
 UP BOUND x163 1
 LO BOUND x164 0
 UP BOUND x164 1
 LO BOUND x165 0
 UP BOUND x165 1
 LO BOUND x166 0
 UP BOUND x166 1
 LO BOUND x167 0
 UP BOUND x167 1
 LO BOUND x168 0
 UP BOUND x168 1
 LO BOUND x169 0
 UP BOUND x169 1
 LO BOUND x170 0
 UP BOUND x170 1
 LO BOUND x171 0
 UP BOUND x171 1
 LO BOUND x172 0
 UP BOUND x172 1
 LO BOUND x173 0
 UP BOUND x173 1
 LO BOUND x174 0
 UP BOUND x174 1
 LO BOUND x175 0
 UP BOUND x175 1
 LO BOUND x176 0
 UP BOUND x176 1
 LO BOUND x177 0
 UP BOUND x177 1
 LO BOUND x178 0
 UP BOUND x178 1
 LO BOUND x179 0
 UP BOUND x179 1
 LO BOUND x180 0
 UP BOUND x180 1
 LO BOUND x181 0
 UP BOUND x181 1
 LO BOUND x182 0
 UP BOUND x182 1
ENDATA
