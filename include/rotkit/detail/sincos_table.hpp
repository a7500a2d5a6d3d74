// rotkit/detail/sincos_table.hpp — the node table of the double sin/cos kernel
// (detail/sincos_double.hpp): sin and cos at x_k = k/128, k = 0 .. 101, each to about 2^-80
// relative, and its signed copy for k = -101 .. 101.
//
// Each value v is stored as {hi, lo} with hi = v rounded to 26 significant bits and
// lo = RN(v - hi) (|v - hi - lo| < 2^-80 |v|), and as RN(v) itself, which the kernel's small terms
// use. Every |r| <= pi/4 + 2^-10 rounds to a node k <= 101. Printed by tools/gen_constants/run.sh
// (MPFR, 2048 bits); re-derived by tests/sincos_table_test.cpp.
#ifndef ROTKIT_DETAIL_SINCOS_TABLE_HPP
#define ROTKIT_DETAIL_SINCOS_TABLE_HPP

#include <cstddef>

#include "../config.hpp"

namespace rotkit::detail {

struct trig_node {
  double sin_hi, sin_lo, cos_hi, cos_lo, sin, cos;
};
inline constexpr std::size_t trig_node_count = 102;
inline constexpr trig_node trig_nodes[trig_node_count] = {
    {0x0p+0, 0x0p+0, 0x1p+0, 0x0p+0, 0x0p+0, 0x1p+0},  // 0
    {0x1.fffeaa8p-8, 0x1.57777743743a2p-35, 0x1.fffcp-1, 0x1.555527d28068p-33, 0x1.fffeaaaaeeeefp-8,
     0x1.fffc000155552p-1},  // 1
    {0x1.fffaaa8p-7, 0x1.77776a76aa4e3p-34, 0x1.fffp-1, 0x1.55549f4a28a28p-29, 0x1.fffaaaaeeeed5p-7,
     0x1.fff000155549fp-1},  // 2
    {0x1.7ff7p-6, 0x1.03325507bf8adp-34, 0x1.ffdc008p-1, -0x1.4008199464946p-29, 0x1.7ff7001033255p-6,
     0x1.ffdc006bff7e6p-1},  // 3
    {0x1.ffeaabp-6, -0x1.11179173501bfp-34, 0x1.ffc0018p-1, -0x1.556c16a76a892p-28, 0x1.ffeaaaeeee86fp-6,
     0x1.ffc00155527d3p-1},  // 4
    {0x1.3feb2bp-5, 0x1.2d45d529d8a84p-33, 0x1.ff9c038p-1, -0x1.f5ac22f33705ap-28, 0x1.3feb2b12d45d5p-5,
     0x1.ff9c03414a7bap-1},  // 5
    {0x1.7fdc01p-5, 0x1.97dd454cc8417p-36, 0x1.ff70068p-1, 0x1.fefccf674c4aap-28, 0x1.7fdc01032fba9p-5,
     0x1.ff7006bfdf99fp-1},  // 6
    {0x1.bfc6d78p-5, 0x1.61b6b031c9fap-35, 0x1.ff3c0c8p-1, 0x1.03a31290adb7cp-33, 0x1.bfc6d78586dacp-5,
     0x1.ff3c0c8103a31p-1},  // 7
    {0x1.ffaaafp-5, -0x1.12b1254b45b4dp-33, 0x1.ff00158p-1, -0x1.5b059659af8f1p-28, 0x1.ffaaaeeed4edbp-5,
     0x1.ff0015549f4d3p-1},  // 8
    {0x1.1fc344p-4, -0x1.3fba08be7a65dp-31, 0x1.febc22p-1, 0x1.5477cf85e4d25p-28, 0x1.1fc343d808befp-4,
     0x1.febc222a8ef9fp-1},  // 9
    {0x1.3facb1p-4, 0x1.68baad4dbcdd6p-31, 0x1.fe7034p-1, 0x1.29ef6ee340bcdp-29, 0x1.3facb12d1755bp-4,
     0x1.fe7034129ef6fp-1},  // 10
    {0x1.5f912p-4, -0x1.77a464a0309ep-31, 0x1.fe1c4cp-1, 0x1.e439f57ea5637p-28, 0x1.5f911fd10b737p-4,
     0x1.fe1c4c3c873ebp-1},  // 11
    {0x1.7f701p-4, 0x1.92a8720d7e169p-31, 0x1.fdc06cp-1, -0x1.0328c96737ea5p-30, 0x1.7f701032550e4p-4,
     0x1.fdc06bf7e6b9bp-1},  // 12
    {0x1.9f4903p-4, -0x1.5517035b2d25p-31, 0x1.fd5c948p-1, 0x1.a1effff68c4bap-28, 0x1.9f4902d55d1f9p-4,
     0x1.fd5c94b43ep-1},  // 13
    {0x1.bf1b788p-4, -0x1.4be37142dcf7cp-31, 0x1.fcf0c8p-1, 0x1.d33623d47af0ep-34, 0x1.bf1b78568391dp-4,
     0x1.fcf0c800e99b1p-1},  // 14
    {0x1.dee6f18p-4, -0x1.3e331a2a1f1c6p-32, 0x1.fc7d078p-1, 0x1.a3791083ae922p-30, 0x1.dee6f16c1cce6p-4,
     0x1.fc7d078d1bc88p-1},  // 15
    {0x1.feaaefp-4, -0x1.7911ca35f9658p-32, 0x1.fc0155p-1, 0x1.3eade9b6d1e6ap-28, 0x1.feaaeee86ee36p-4,
     0x1.fc015527d5bd3p-1},  // 16
    {0x1.0f3379p-3, -0x1.11471744f72f2p-30, 0x1.fb7db28p-1, 0x1.ff034aa43b5bfp-28, 0x1.0f3378ddd71d1p-3,
     0x1.fb7db2bfe0695p-1},  // 17
    {0x1.1f0d3d8p-3, -0x1.40c5456ef950ap-33, 0x1.faf2228p-1, -0x1.c3b42d0a95671p-29, 0x1.1f0d3d7afceafp-3,
     0x1.faf22263c4bd3p-1},  // 18
    {0x1.2ee286p-3, -0x1.b5477179343c1p-31, 0x1.fa5ea68p-1, -0x1.f1e486fdf64b2p-28, 0x1.2ee285e4ab88fp-3,
     0x1.fa5ea641c36f2p-1},  // 19
    {0x1.3eb313p-3, -0x1.d14c9a5705333p-30, 0x1.f9c3408p-1, 0x1.3e621438b6d61p-28, 0x1.3eb312c5d66cbp-3,
     0x1.f9c340a7cc428p-1},  // 20
    {0x1.4e7ea5p-3, -0x1.1d06c266b624dp-30, 0x1.f91ff4p-1, 0x1.ba6807417e059p-32, 0x1.4e7ea4dc5f27bp-3,
     0x1.f91ff40374d01p-1},  // 21
    {0x1.5e44fdp-3, -0x1.7b64356f44306p-33, 0x1.f874c3p-1, -0x1.e1130a7194538p-29, 0x1.5e44fcfa126f3p-3,
     0x1.f874c2e1eecf6p-1},  // 22
    {0x1.6e05dcp-3, 0x1.69352fff669d2p-33, 0x1.f7c1bp-1, -0x1.0021dc31eab79p-29, 0x1.6e05dc05a4d4cp-3,
     0x1.f7c1afeffde24p-1},  // 23
    {0x1.7dc103p-3, -0x1.14352ba952bc7p-33, 0x1.f706bep-1, -0x1.84c791698c80cp-31, 0x1.7dc102fbaf2b5p-3,
     0x1.f706bdf9ece1cp-1},  // 24
    {0x1.8d7633p-3, -0x1.0556bc483e899p-31, 0x1.f643fp-1, -0x1.47d532d29fea8p-29, 0x1.8d7632efaa944p-3,
     0x1.f643efeb82acdp-1},  // 25
    {0x1.9d252dp-3, 0x1.9d86246710f6p-32, 0x1.f57949p-1, -0x1.804c3470e2f96p-28, 0x1.9d252d0cec312p-3,
     0x1.f57948cff6797p-1},  // 26
    {0x1.accdb28p-3, 0x1.7a0764ccef895p-31, 0x1.f4a6ccp-1, -0x1.70e2c35d841e2p-28, 0x1.accdb297a0765p-3,
     0x1.f4a6cbd1e3a79p-1},  // 27
    {0x1.bc6f85p-3, -0x1.239e6698f96a5p-31, 0x1.f3cc7cp-1, 0x1.d9e8b6f6f2e29p-28, 0x1.bc6f84edc6199p-3,
     0x1.f3cc7c3b3d16ep-1},  // 28
    {0x1.cc0a658p-3, 0x1.0513453cb97b2p-32, 0x1.f2ea5d8p-1, -0x1.58002519def5p-30, 0x1.cc0a6588289a3p-3,
     0x1.f2ea5d753ffedp-1},  // 29
    {0x1.db9e16p-3, -0x1.2968c132e20d7p-33, 0x1.f20073p-1, 0x1.0cc93e6e50106p-30, 0x1.db9e15fb5a5dp-3,
     0x1.f20073086649fp-1},  // 30
    {0x1.eb2a58p-3, -0x1.d469750be06afp-33, 0x1.f10ec08p-1, 0x1.c5873b7641c9ep-29, 0x1.eb2a57f8ae5a3p-3,
     0x1.f10ec09c5873bp-1},  // 31
    {0x1.faaeed8p-3, -0x1.867544a2bb10ap-30, 0x1.f0154ap-1, -0x1.0422bd161f0b3p-30, 0x1.faaeed4f31577p-3,
     0x1.f01549f7deea1p-1},  // 32
    {0x1.0515ccp-2, -0x1.35d548cdc614fp-31, 0x1.ef1413p-1, 0x1.a5e4b6aaf27b9p-34, 0x1.0515cbf65155cp-2,
     0x1.ef141300d2f26p-1},  // 33
    {0x1.0cd00dp-2, -0x1.0c9bca67ec283p-30, 0x1.ee0b1f8p-1, 0x1.e0788dfc805b9p-28, 0x1.0cd00cef36436p-2,
     0x1.ee0b1fbc0f11cp-1},  // 34
    {0x1.14861a8p-2, 0x1.4a6ef564177e5p-29, 0x1.ecfa748p-1, -0x1.95082f855b429p-28, 0x1.14861aa94ddebp-2,
     0x1.ecfa744d5efa1p-1},  // 35
    {0x1.1c37d68p-2, -0x1.9ca3c4d73f12p-29, 0x1.ebe215p-1, -0x1.1220b0817cf89p-30, 0x1.1c37d64c6b876p-2,
     0x1.ebe214f76efa8p-1},  // 36
    {0x1.23e521p-2, 0x1.1aaf35ac3dff3p-30, 0x1.eac206p-1, 0x1.bbaf4f12c1d54p-29, 0x1.23e52111aaf36p-2,
     0x1.eac2061bbaf4fp-1},  // 37
    {0x1.2b8ddc8p-2, -0x1.e0a5b06eaac76p-29, 0x1.e99a4cp-1, 0x1.d3e6c15bb369dp-28, 0x1.2b8ddc43eb49fp-2,
     0x1.e99a4c3a7cd83p-1},  // 38
    {0x1.3331e98p-2, -0x1.fdb03c43e6929p-29, 0x1.e86aecp-1, -0x1.acac253634281p-30, 0x1.3331e94049f87p-2,
     0x1.e86aebf29a9edp-1},  // 39
    {0x1.3ad1298p-2, -0x1.2c584ffefc2abp-31, 0x1.e733eap-1, 0x1.93d3fa6f5d32bp-33, 0x1.3ad129769d3d8p-2,
     0x1.e733ea0193d4p-1},  // 40
    {0x1.426b7e8p-2, -0x1.6119697c271d6p-30, 0x1.e5f54b8p-1, -0x1.e48b17d029e06p-28, 0x1.426b7e69ee697p-2,
     0x1.e5f54b436e9dp-1},  // 41
    {0x1.4a00c98p-2, 0x1.879e90304774dp-29, 0x1.e4af148p-1, 0x1.95224dd2e6bfap-28, 0x1.4a00c9b0f3d2p-2,
     0x1.e4af14b2a449cp-1},  // 42
    {0x1.5190edp-2, -0x1.2eb10b2654755p-31, 0x1.e3614b8p-1, -0x1.7f295b24ef275p-29, 0x1.5190ecf68a77ap-2,
     0x1.e3614b680d6a5p-1},  // 43
    {0x1.591bcap-2, -0x1.7429a341c5a2ap-32, 0x1.e20bf48p-1, 0x1.acd6c0f4cfa8ap-29, 0x1.591bc9fa2f597p-2,
     0x1.e20bf49acd6c1p-1},  // 44
    {0x1.60a1428p-2, 0x1.0787751b1fd81p-30, 0x1.e0af158p-1, 0x1.01ede707fa39cp-28, 0x1.60a1429078775p-2,
     0x1.e0af15a03dbcep-1},  // 45
    {0x1.6821388p-2, 0x1.1c6bfb44eedcp-29, 0x1.df4ab4p-1, -0x1.4278a278b62ap-29, 0x1.682138a38d7f7p-2,
     0x1.df4ab3ebd875ep-1},  // 46
    {0x1.6f9b8ep-2, 0x1.9d012aa85782ap-29, 0x1.ddded5p-1, 0x1.e451abc2fe6e5p-30, 0x1.6f9b8e33a0255p-2,
     0x1.ddded50f228d6p-1},  // 47
    {0x1.7710258p-2, -0x1.44def616ead73p-29, 0x1.dc6b7e8p-1, 0x1.ccac89052cd92p-28, 0x1.7710255764214p-2,
     0x1.dc6b7eb995912p-1},  // 48
    {0x1.7e7eep-2, 0x1.e436a6c938865p-29, 0x1.daf0b68p-1, 0x1.c44741b4493c5p-28, 0x1.7e7ee03c86d4ep-2,
     0x1.daf0b6b888e83p-1},  // 49
    {0x1.85e7a1p-2, 0x1.4134a4b1481d3p-29, 0x1.d96e83p-1, -0x1.1cac47004f215p-30, 0x1.85e7a12826949p-2,
     0x1.d96e82f71a9dcp-1},  // 50
    {0x1.8d4a4a8p-2, -0x1.16cda15dafe8bp-31, 0x1.d7e4e98p-1, -0x1.e84b613b77035p-33, 0x1.8d4a4a774992fp-2,
     0x1.d7e4e97e17b4ap-1},  // 51
    {0x1.94a6be8p-2, 0x1.f546c4a58c7bp-30, 0x1.d653f08p-1, -0x1.837f80bb11b22p-30, 0x1.94a6be9f546c5p-2,
     0x1.d653f073e404p-1},  // 52
    {0x1.9bfcep-2, 0x1.740288213c734p-29, 0x1.d4bb9ep-1, 0x1.c619e07cd2edep-29, 0x1.9bfce02e8051p-2,
     0x1.d4bb9e1c619ep-1},  // 53
    {0x1.a34c92p-2, -0x1.9d799b0d18872p-29, 0x1.d31bf9p-1, -0x1.3941fce19f22dp-28, 0x1.a34c91cc50ccap-2,
     0x1.d31bf8d8d7c06p-1},  // 54
    {0x1.aa95b6p-2, 0x1.d0493b69d6c15p-29, 0x1.d17507p-1, 0x1.3eca7821aa564p-28, 0x1.aa95b63a09277p-2,
     0x1.d1750727d94fp-1},  // 55
    {0x1.b1d8308p-2, -0x1.66f4f4b5c4859p-29, 0x1.cfc6cf8p-1, 0x1.2956cfb16b6aap-28, 0x1.b1d8305321617p-2,
     0x1.cfc6cfa52ad9fp-1},  // 56
    {0x1.b913e3p-2, 0x1.b758850e3a968p-31, 0x1.ce1159p-1, 0x1.3505ca8f89cdep-30, 0x1.b913e30dbac43p-2,
     0x1.ce115909a82e5p-1},  // 57
    {0x1.c048b18p-2, -0x1.3afd737300cc5p-32, 0x1.cc54aap-1, 0x1.594b970a770b1p-28, 0x1.c048b17b140a3p-2,
     0x1.cc54aa2b2972ep-1},  // 58
    {0x1.c7767fp-2, -0x1.c017310f58a69p-29, 0x1.ca90cap-1, -0x1.cc17a8a3540a4p-32, 0x1.c7767ec7fd19ep-2,
     0x1.ca90c9fc67d0bp-1},  // 59
    {0x1.ce9d2ep-2, 0x1.ea528f6d0375fp-29, 0x1.c8c5bf8p-1, 0x1.9c35086acf468p-30, 0x1.ce9d2e3d4a51fp-2,
     0x1.c8c5bf8ce1a84p-1},  // 60
    {0x1.d5bca38p-2, -0x1.fdc4cf5aeb76bp-29, 0x1.c6f392p-1, 0x1.17ca7545f1202p-30, 0x1.d5bca34047661p-2,
     0x1.c6f39208be53bp-1},  // 61
    {0x1.dcd4c18p-2, -0x1.66b1b2de56724p-29, 0x1.c51a488p-1, 0x1.c58baef72225ep-28, 0x1.dcd4c15329c9ap-2,
     0x1.c51a48b8b175ep-1},  // 62
    {0x1.e3e56cp-2, 0x1.582a68ef5b7dfp-30, 0x1.c339ebp-1, 0x1.ddd808d542846p-33, 0x1.e3e56c1582a69p-2,
     0x1.c339eb01ddd81p-1},  // 63
    {0x1.eaee878p-2, -0x1.da7d080bc4da2p-29, 0x1.c152808p-1, -0x1.a482b06248445p-29, 0x1.eaee8744b05fp-2,
     0x1.c1528065b7d5p-1},  // 64
    {0x1.f1eff68p-2, 0x1.e27cbda2e425fp-29, 0x1.bf64108p-1, 0x1.e75366def5c59p-33, 0x1.f1eff6bc4f97bp-2,
     0x1.bf641081e7536p-1},  // 65
    {0x1.f8e99e8p-2, -0x1.2a86d1cc4d5eap-31, 0x1.bd6ea3p-1, 0x1.0294f52637799p-29, 0x1.f8e99e76abc97p-2,
     0x1.bd6ea310294f5p-1},  // 66
    {0x1.ffdb628p-2, 0x1.a5eaf47d2a64cp-31, 0x1.bb724p-1, -0x1.9cf0cdd1a85b7p-29, 0x1.ffdb628d2f57ap-2,
     0x1.bb723fe630f32p-1},  // 67
    {0x1.0362938p-1, 0x1.c69954b49cca2p-29, 0x1.b96eefp-1, -0x1.4ef7e3eba5c34p-30, 0x1.0362939c69955p-1,
     0x1.b96eeef58840ep-1},  // 68
    {0x1.06d3688p-1, -0x1.6b91a4b02946fp-29, 0x1.b764b88p-1, -0x1.a47d9f3eb0918p-28, 0x1.06d3686946e5bp-1,
     0x1.b764b84b704c2p-1},  // 69
    {0x1.0a4022p-1, -0x1.61efff5bd90e8p-29, 0x1.b553a4p-1, 0x1.0c104e0c7fbcap-29, 0x1.0a4021e9e1001p-1,
     0x1.b553a410c104ep-1},  // 70
    {0x1.0da8b28p-1, -0x1.4a98d269637bcp-29, 0x1.b33bba8p-1, 0x1.391290f53528fp-30, 0x1.0da8b26b5672ep-1,
     0x1.b33bba89c8948p-1},  // 71
    {0x1.110d0c8p-1, -0x1.a4b1e244dcecdp-28, 0x1.b11d04p-1, 0x1.62a4c623baac4p-29, 0x1.110d0c4b69c3bp-1,
     0x1.b11d04162a4c6p-1},  // 72
    {0x1.146d22p-1, -0x1.d201f72035651p-31, 0x1.aef789p-1, 0x1.85e93a607c9d8p-28, 0x1.146d21f8b7f82p-1,
     0x1.aef78930bd275p-1},  // 73
    {0x1.17c8e6p-1, -0x1.a2249fd94351ep-30, 0x1.accb528p-1, -0x1.09621a9c1255dp-29, 0x1.17c8e5f2eedbp-1,
     0x1.accb526f69de5p-1},  // 74
    {0x1.1b204bp-1, -0x1.a7e81187c6432p-28, 0x1.aa98688p-1, 0x1.844897fc8f854p-32, 0x1.1b204acb02fddp-1,
     0x1.aa98688308913p-1},  // 75
    {0x1.1e7343p-1, 0x1.1b2ba6122a3fap-28, 0x1.a85ed4p-1, 0x1.b9f0168cdf032p-28, 0x1.1e7343236574cp-1,
     0x1.a85ed4373e02dp-1},  // 76
    {0x1.21c1c18p-1, 0x1.81ca678796cc9p-28, 0x1.a61e9e8p-1, -0x1.b4f2a153e678fp-30, 0x1.21c1c1b0394cfp-1,
     0x1.a61e9e72586afp-1},  // 77
    {0x1.250bb9p-1, 0x1.bc45dd9ea3d02p-28, 0x1.a3d7dp-1, 0x1.a95ee752e48a2p-28, 0x1.250bb93788bbbp-1,
     0x1.a3d7d0352bdcfp-1},  // 78
    {0x1.28511c8p-1, 0x1.17a066bf8838ap-29, 0x1.a18a728p-1, 0x1.aee445032bc4bp-29, 0x1.28511c917a067p-1,
     0x1.a18a729aee445p-1},  // 79
    {0x1.2b91de8p-1, 0x1.44210ec0b91c5p-28, 0x1.9f368fp-1, -0x1.37683da3a4019p-28, 0x1.2b91dea88421ep-1,
     0x1.9f368ed912f85p-1},  // 80
    {0x1.2ecdf28p-1, -0x1.973df62caa81fp-31, 0x1.9cdc2ep-1, 0x1.f92f2e27f3222p-28, 0x1.2ecdf279a3082p-1,
     0x1.9cdc2e3f25e5cp-1},  // 81
    {0x1.32054bp-1, 0x1.48bc4f7dad082p-29, 0x1.9a7b5ap-1, 0x1.b5328a2e459fap-28, 0x1.32054b148bc4fp-1,
     0x1.9a7b5a36a6514p-1},  // 82
    {0x1.3537db8p-1, 0x1.be03671b327e8p-29, 0x1.98141c8p-1, -0x1.e8f677c5c00ffp-28, 0x1.3537db9be0367p-1,
     0x1.98141c42e131p-1},  // 83
    {0x1.3865978p-1, -0x1.d4ebea910fadbp-28, 0x1.95a67ep-1, 0x1.963f97a0812efp-34, 0x1.386597456282bp-1,
     0x1.95a67e00cb1fdp-1},  // 84
    {0x1.3b8e718p-1, -0x1.2ebdfb197653ap-28, 0x1.933289p-1, 0x1.36cf48c8912p-28, 0x1.3b8e715a2840ap-1,
     0x1.93328926d9e92p-1},  // 85
    {0x1.3eb25dp-1, 0x1.b66a9cf906a3cp-28, 0x1.90b8478p-1, 0x1.376bdb780a77bp-31, 0x1.3eb25d36cd53ap-1,
     0x1.90b84784ddaf7p-1},  // 86
    {0x1.41d14e8p-1, -0x1.a2cc37d73ee06p-28, 0x1.8e37c3p-1, 0x1.ecd6875ce2da5p-32, 0x1.41d14e4ba679p-1,
     0x1.8e37c303d9ad1p-1},  // 87
    {0x1.44eb38p-1, 0x1.cf386ab04a4f8p-29, 0x1.8bb1058p-1, 0x1.2ee48030c7c08p-28, 0x1.44eb381cf386bp-1,
     0x1.8bb105a5dc9p-1},  // 88
    {0x1.48000e8p-1, -0x1.e77530b63294fp-28, 0x1.8924198p-1, 0x1.761c7dc48d9c4p-31, 0x1.48000e431159fp-1,
     0x1.89241985d871fp-1},  // 89
    {0x1.4b0fc48p-1, -0x1.55489efef25fbp-29, 0x1.869109p-1, -0x1.442c9cecc7002p-28, 0x1.4b0fc46aab761p-1,
     0x1.869108d77a6c6p-1},  // 90
    {0x1.4e1a4e8p-1, -0x1.589572b4925f1p-28, 0x1.83f7dep-1, -0x1.8fe3600454b3ep-29, 0x1.4e1a4e54ed51bp-1,
     0x1.83f7dde701cap-1},  // 91
    {0x1.511fap-1, -0x1.4265722b81d0cp-28, 0x1.8158a3p-1, 0x1.916d5ce21746fp-29, 0x1.511f9fd7b351cp-1,
     0x1.8158a31916d5dp-1},  // 92
    {0x1.541fadp-1, -0x1.12246dedcd3d8p-28, 0x1.7eb363p-1, -0x1.55eb77f2f14d3p-29, 0x1.541facddbb724p-1,
     0x1.7eb362eaa1488p-1},  // 93
    {0x1.571a698p-1, -0x1.92a64cf1bde26p-29, 0x1.7c0828p-1, -0x1.ec356238e7adbp-30, 0x1.571a6966d59b3p-1,
     0x1.7c0827f09e54fp-1},  // 94
    {0x1.5a0fc98p-1, 0x1.02742313e8ea4p-30, 0x1.7956fdp-1, -0x1.404d5eb564eddp-28, 0x1.5a0fc98813a12p-1,
     0x1.7956fcd7f6543p-1},  // 95
    {0x1.5cffc18p-1, -0x1.4070f29a4d324p-29, 0x1.769fec8p-1, -0x1.aadee11827d5dp-29, 0x1.5cffc16bf8f0dp-1,
     0x1.769fec655211fp-1},  // 96
    {0x1.5fea458p-1, -0x1.6ab0d45e92621p-28, 0x1.73e3018p-1, -0x1.6208be2ba75c8p-30, 0x1.5fea4552a9e57p-1,
     0x1.73e30174efba1p-1},  // 97
    {0x1.62cf498p-1, 0x1.21ac7884899ebp-29, 0x1.712047p-1, -0x1.62261ebda4f5bp-31, 0x1.62cf49921ac79p-1,
     0x1.712046fa77678p-1},  // 98
    {0x1.65aec28p-1, 0x1.63e755449be5bp-29, 0x1.6e57c8p-1, 0x1.9eabcb01436f7p-34, 0x1.65aec2963e755p-1,
     0x1.6e57c800cf55ep-1},  // 99
    {0x1.6888a5p-1, -0x1.ecb4d15adf4dep-29, 0x1.6b898f8p-1, 0x1.4f7dae915ac78p-28, 0x1.6888a4e134b2fp-1,
     0x1.6b898fa9efb5dp-1},  // 100
    {0x1.6b5ce5p-1, 0x1.6f0433d455d4ep-30, 0x1.68b5a9p-1, 0x1.75b1294cadca5p-28, 0x1.6b5ce50b7821ap-1,
     0x1.68b5a92eb6253p-1},  // 101
};

// The nodes k = -101 .. 101 at index k + 101: sin x_-k = -sin x_k (every part negated),
// cos x_-k = cos x_k, node 0 once with sin = +0. The kernel takes the node nearest the signed
// r.hi from it, so it needs no |r| and no sign transfer to the low word or to the sine. Every
// operation on the negated values is the negation of the one on the positive values
// (RN(-a) = -RN(a), and the kernel's 2^-35 split rounds -d to -split(d): 1.5 * 2^17 is even on
// its grid), so the results are bit for bit those of sign transfer.
inline constexpr std::size_t trig_signed_node_count = 2 * trig_node_count - 1;
struct trig_signed_node_table {
  trig_node v[trig_signed_node_count];
};
constexpr trig_signed_node_table make_trig_signed_nodes() noexcept {
  trig_signed_node_table t{};
  for (std::size_t k = 0; k < trig_node_count; ++k) {
    const trig_node& n = trig_nodes[k];
    t.v[trig_node_count - 1 + k] = n;
    t.v[trig_node_count - 1 - k] = {-n.sin_hi, -n.sin_lo, n.cos_hi, n.cos_lo, -n.sin, n.cos};
  }
  t.v[trig_node_count - 1] = trig_nodes[0];  // node 0 once, with sin = +0
  return t;
}
inline constexpr trig_signed_node_table trig_signed_nodes = make_trig_signed_nodes();

}  // namespace rotkit::detail

#endif  // ROTKIT_DETAIL_SINCOS_TABLE_HPP
