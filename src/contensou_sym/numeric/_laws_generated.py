"""Generated from contensou_sym.generate._ladder_data by contensou_sym.generate.ladder_laws.numeric_source(); do not edit.

LAWS rows: (key, name, quantity, n, num, den, max_rel, k_at_max, float64_rel, proved); the kernel of
a law is <key with ':' -> '_'>_loop / _array: F = t·P(t)/Q(t), M = (1 − t)·P(t)/Q(t), t = k/(1 + k),
P = num, Q = den (increasing powers); its values are within max_rel + float64_rel of the exact
law (relative; where a value is subnormal, within that plus 2^-1074).  max_rel is the upper end of
the ball-arithmetic enclosure of the law's max relative error (PROVED), rounded up; k_at_max the
measured argmax; proved: max_rel is a proved bound (float64_rel is one too: kernel_rounding_bound).
"""

import numpy as np

from ._kernels import jit

# pade[1/1] law of the force: numerator P, increasing powers of t
FORCE_PADE_1_P = (
    1.1780972450961724,
)
# pade[1/1] law of the force: denominator Q, increasing powers of t
FORCE_PADE_1_Q = (
    1.0,
    0.17809724509617247,
)
# minimax[1/1] law of the force: numerator P, increasing powers of t
FORCE_MINIMAX_1_P = (
    1.5472696911166641,
)
# minimax[1/1] law of the force: denominator Q, increasing powers of t
FORCE_MINIMAX_1_Q = (
    1.0,
    0.5472696911166642,
)
# pade[2/2] law of the force: numerator P, increasing powers of t
FORCE_PADE_2_P = (
    1.1780972450961724,
    0.2098158738070186,
)
# pade[2/2] law of the force: denominator Q, increasing powers of t
FORCE_PADE_2_Q = (
    1.0,
    -0.8219027549038276,
    1.2098158738070186,
)
# minimax[2/2] law of the force: numerator P, increasing powers of t
FORCE_MINIMAX_2_P = (
    1.0743977793036743,
    2.0006735321385345,
)
# minimax[2/2] law of the force: denominator Q, increasing powers of t
FORCE_MINIMAX_2_Q = (
    1.0,
    -0.9256022206963257,
    3.0006735321385345,
)
# pade[3/3] law of the force: numerator P, increasing powers of t
FORCE_PADE_3_P = (
    1.1780972450961724,
    -0.7848967204254543,
    1.1634167378433724,
)
# pade[3/3] law of the force: denominator Q, increasing powers of t
FORCE_PADE_3_Q = (
    1.0,
    -1.6662410286524185,
    1.9037798270717277,
    0.3190784640947815,
)
# minimax[3/3] law of the force: numerator P, increasing powers of t
FORCE_MINIMAX_3_P = (
    1.2199860768479602,
    -1.5929153298074072,
    9.101125284807587,
)
# minimax[3/3] law of the force: denominator Q, increasing powers of t
FORCE_MINIMAX_3_Q = (
    1.0,
    -0.9071943199672258,
    -0.3385545361770351,
    8.9739448879924,
)
# pade[4/4] law of the force: numerator P, increasing powers of t
FORCE_PADE_4_P = (
    1.1780972450961724,
    -1.9354412886977128,
    2.1270824892577678,
    0.33992221957220725,
)
# pade[4/4] law of the force: denominator Q, increasing powers of t
FORCE_PADE_4_Q = (
    1.0,
    -2.6428535901887416,
    3.6983772836798727,
    -1.6777021496426612,
    1.3318391213799647,
)
# minimax[4/4] law of the force: numerator P, increasing powers of t
FORCE_MINIMAX_4_P = (
    1.173882693839713,
    -3.3269406785100983,
    2.337522195545513,
    2.22702981048223,
)
# minimax[4/4] law of the force: denominator Q, increasing powers of t
FORCE_MINIMAX_4_Q = (
    1.0,
    -3.999961770167873,
    6.772519561840216,
    -6.339864893132358,
    4.978801122817372,
)
# pade[5/5] law of the force: numerator P, increasing powers of t
FORCE_PADE_5_P = (
    1.1780972450961724,
    -3.055645924256133,
    3.995959148681279,
    -1.4974298607173706,
    1.234234376821976,
)
# pade[5/5] law of the force: denominator Q, increasing powers of t
FORCE_PADE_5_Q = (
    1.0,
    -3.593712816981156,
    6.235588288479329,
    -5.061361618498545,
    2.830749283745203,
    0.4439518488810918,
)
# minimax[5/5] law of the force: numerator P, increasing powers of t
FORCE_MINIMAX_5_P = (
    1.1791435177660228,
    -5.685969603387279,
    10.745900767619277,
    -10.526704225545293,
    5.877086231047006,
)
# minimax[5/5] law of the force: denominator Q, increasing powers of t
FORCE_MINIMAX_5_Q = (
    1.0,
    -5.770616684726766,
    13.466501096903569,
    -15.303188257235593,
    6.9569020248679685,
    1.239858507690555,
)
# pade[6/6] law of the force: numerator P, increasing powers of t
FORCE_PADE_6_P = (
    1.1780972450961724,
    -4.2139599729183495,
    7.061257026328721,
    -5.4963828352386725,
    3.011619611416989,
    0.44415903859595485,
)
# pade[6/6] law of the force: denominator Q, increasing powers of t
FORCE_PADE_6_Q = (
    1.0,
    -4.5769203183005045,
    9.820701439274337,
    -11.303485853101925,
    8.138531975192002,
    -2.52753920293978,
    1.4335020731566868,
)
# minimax[6/6] law of the force: numerator P, increasing powers of t
FORCE_MINIMAX_6_P = (
    1.1776648493897446,
    -7.249153214213037,
    17.489524311694105,
    -19.155588187255926,
    5.850533462028899,
    4.055868051031281,
)
# minimax[6/6] law of the force: denominator Q, increasing powers of t
FORCE_MINIMAX_6_Q = (
    1.0,
    -7.183451578692281,
    21.768909540726618,
    -36.04435109902387,
    36.2692756326001,
    -24.66423682487771,
    11.022703601942213,
)
# pade[7/7] law of the force: numerator P, increasing powers of t
FORCE_PADE_7_P = (
    1.1780972450961724,
    -5.3649665109372675,
    11.198908152672466,
    -12.385217313741622,
    8.378495147258002,
    -2.2068001419176495,
    1.3131048319423713,
)
# pade[7/7] law of the force: denominator Q, increasing powers of t
FORCE_PADE_7_Q = (
    1.0,
    -5.553925011936774,
    14.309853490496502,
    -20.907308700873546,
    19.175287400559064,
    -10.222421892174228,
    3.7564207432576406,
    0.5537153810438176,
)
# minimax[7/7] law of the force: numerator P, increasing powers of t
FORCE_MINIMAX_7_P = (
    1.1782396698656097,
    -9.441604224715485,
    31.42516906532233,
    -56.23540585783673,
    59.43656081711353,
    -38.960519680407124,
    14.17242049632176,
)
# minimax[7/7] law of the force: denominator Q, increasing powers of t
FORCE_MINIMAX_7_Q = (
    1.0,
    -9.00265869101546,
    34.69840726058914,
    -74.05303810362145,
    93.53107003842663,
    -66.68200187647643,
    19.28464862901248,
    2.798433028748977,
)
# pade[0/1] law of the moment: numerator P, increasing powers of t
MOMENT_PADE_1_P = (
    0.5890486225480862,
)
# pade[0/1] law of the moment: denominator Q, increasing powers of t
MOMENT_PADE_1_Q = (
    1.0,
    1.9452431127404313,
)
# pade[1/2] law of the moment: numerator P, increasing powers of t
MOMENT_PADE_2_P = (
    0.5890486225480862,
    1.1458427760809027,
)
# pade[1/2] law of the moment: denominator Q, increasing powers of t
MOMENT_PADE_2_Q = (
    1.0,
    0.9452431127404312,
    6.7292138804045125,
)
# minimax[1/2] law of the moment: numerator P, increasing powers of t
MOMENT_MINIMAX_2_P = (
    0.5890486225480862,
    0.04998837490816707,
)
# minimax[1/2] law of the moment: denominator Q, increasing powers of t
MOMENT_MINIMAX_2_Q = (
    1.0,
    -0.9151370990531663,
    3.110322086334433,
)
# pade[2/3] law of the moment: numerator P, increasing powers of t
MOMENT_PADE_3_P = (
    0.5890486225480862,
    -0.030401801394815086,
    2.2325466573836388,
)
# pade[2/3] law of the moment: denominator Q, increasing powers of t
MOMENT_PADE_3_Q = (
    1.0,
    -1.051611701022751,
    4.841700620552289,
    9.165878473155011,
)
# minimax[2/3] law of the moment: numerator P, increasing powers of t
MOMENT_MINIMAX_3_P = (
    0.5890486225480862,
    -1.6126987276532618,
    2.311673006904896,
)
# minimax[2/3] law of the moment: denominator Q, increasing powers of t
MOMENT_MINIMAX_3_Q = (
    1.0,
    -3.1351514779056777,
    2.3438117005786316,
    6.231454286325649,
)
# pade[3/4] law of the moment: numerator P, increasing powers of t
MOMENT_PADE_4_P = (
    0.5890486225480862,
    -0.4823627653718147,
    1.337136877148271,
    3.5729103123946415,
)
# pade[3/4] law of the moment: denominator Q, increasing powers of t
MOMENT_PADE_4_Q = (
    1.0,
    -1.8188844637056047,
    4.088878528650754,
    3.976682404059808,
    17.836988764590963,
)
# minimax[3/4] law of the moment: numerator P, increasing powers of t
MOMENT_MINIMAX_4_P = (
    0.5890486225480862,
    -2.0774566260288774,
    1.980705620213804,
    0.5867504912957726,
)
# minimax[3/4] law of the moment: denominator Q, increasing powers of t
MOMENT_MINIMAX_4_Q = (
    1.0,
    -4.526799904976073,
    8.717789767453285,
    -10.598575573488047,
    10.80282625115476,
)
# pade[4/5] law of the moment: numerator P, increasing powers of t
MOMENT_PADE_5_P = (
    0.5890486225480862,
    -1.2832956434038576,
    2.2307788528022887,
    0.14903166652192726,
    5.211116676970504,
)
# pade[4/5] law of the moment: denominator Q, increasing powers of t
MOMENT_PADE_5_Q = (
    1.0,
    -3.1785903476908604,
    6.9656781489532795,
    -4.712674133975278,
    11.827159872390542,
    22.58182733751706,
)
# minimax[4/5] law of the moment: numerator P, increasing powers of t
MOMENT_MINIMAX_5_P = (
    0.5890486225480862,
    -3.219488046281424,
    7.197536042818746,
    -8.857967490465834,
    5.740091481658716,
)
# minimax[4/5] law of the moment: denominator Q, increasing powers of t
MOMENT_MINIMAX_5_Q = (
    1.0,
    -6.354608045966599,
    16.707387751408085,
    -19.528952808793616,
    0.8897216766870624,
    14.532554478056518,
)
# pade[5/6] law of the moment: numerator P, increasing powers of t
MOMENT_PADE_6_P = (
    0.5890486225480862,
    -3.5151241185662085,
    8.268795757369716,
    -9.462251034996347,
    5.179127740409952,
    -1.0070503098065096,
)
# pade[5/6] law of the moment: denominator Q, increasing powers of t
MOMENT_PADE_6_Q = (
    1.0,
    -6.967460043214439,
    21.005003704043055,
    -35.06861997066782,
    34.55106021267203,
    -19.35017720843063,
    5.092926590391244,
)
# minimax[5/6] law of the moment: numerator P, increasing powers of t
MOMENT_MINIMAX_6_P = (
    0.5890486225480862,
    -4.006841908503353,
    10.592173472628755,
    -12.639766211090883,
    4.63416188733098,
    2.0276985636482987,
)
# minimax[5/6] law of the moment: denominator Q, increasing powers of t
MOMENT_MINIMAX_6_Q = (
    1.0,
    -7.802226089878107,
    26.030962673140422,
    -48.586942002355116,
    58.783319099565645,
    -52.84945862374639,
    29.406717076082966,
)
# pade[6/7] law of the moment: numerator P, increasing powers of t
MOMENT_PADE_7_P = (
    0.5890486225480862,
    -2.4928864319174044,
    5.3264201555760895,
    -5.579543498788803,
    5.067969826978857,
    0.5632846515863386,
    9.784100947439725,
)
# pade[6/7] law of the moment: denominator Q, increasing powers of t
MOMENT_PADE_7_Q = (
    1.0,
    -5.23205544753464,
    14.274467146139834,
    -21.74659437844369,
    24.511136277019876,
    -12.079196705131794,
    22.312029083404873,
    43.252185391659985,
)
# minimax[6/7] law of the moment: numerator P, increasing powers of t
MOMENT_MINIMAX_7_P = (
    0.5890486225480862,
    -5.063799916712844,
    18.261886577616472,
    -36.25830751785413,
    44.386248601621226,
    -34.83144489700772,
    14.405040991316726,
)
# minimax[6/7] law of the moment: denominator Q, increasing powers of t
MOMENT_MINIMAX_7_Q = (
    1.0,
    -9.573179531515592,
    39.9594589093805,
    -93.55936786645972,
    126.90005564279888,
    -81.09287277456092,
    -11.398054947762501,
    35.207322875758436,
)

LAWS = (
    ('force:pade:1', 'pade[1/1]', 'force', 1, FORCE_PADE_1_P, FORCE_PADE_1_Q, 0.39140025394123, 0.905918500382771, 1.5458407535569377e-15, True),
    ('force:minimax:1', 'minimax[1/1]', 'force', 1, FORCE_MINIMAX_1_P, FORCE_MINIMAX_1_Q, 0.31336330474692004, 0.9591921475428516, 1.4612447158365367e-15, True),
    ('force:pade:2', 'pade[2/2]', 'force', 2, FORCE_PADE_2_P, FORCE_PADE_2_Q, 0.18887278305128002, 0.9167926700459623, 3.81623859845811e-15, True),
    ('force:minimax:2', 'minimax[2/2]', 'force', 2, FORCE_MINIMAX_2_P, FORCE_MINIMAX_2_Q, 0.08802284041364801, 0.9964152631994884, 2.996817955451224e-15, True),
    ('force:pade:3', 'pade[3/3]', 'force', 3, FORCE_PADE_3_P, FORCE_PADE_3_Q, 0.11027461551203001, 0.9259015579584386, 8.578324636817405e-15, True),
    ('force:minimax:3', 'minimax[3/3]', 'force', 3, FORCE_MINIMAX_3_P, FORCE_MINIMAX_3_Q, 0.03555634471428901, 0.4592893275036947, 4.804793245562935e-15, True),
    ('force:pade:4', 'pade[4/4]', 'force', 4, FORCE_PADE_4_P, FORCE_PADE_4_Q, 0.07053828237435401, 0.9334153846666083, 2.2838638084145366e-14, True),
    ('force:minimax:4', 'minimax[4/4]', 'force', 4, FORCE_MINIMAX_4_P, FORCE_MINIMAX_4_Q, 0.0035774222155227, 0.9639743676784427, 6.844875411378724e-14, True),
    ('force:pade:5', 'pade[5/5]', 'force', 5, FORCE_PADE_5_P, FORCE_PADE_5_Q, 0.048483128421379, 0.9395420048475565, 5.990777172484379e-14, True),
    ('force:minimax:5', 'minimax[5/5]', 'force', 5, FORCE_MINIMAX_5_P, FORCE_MINIMAX_5_Q, 0.0008881038252549, 1.1619892779886998, 7.802588564861569e-13, True),
    ('force:pade:6', 'pade[6/6]', 'force', 6, FORCE_PADE_6_P, FORCE_PADE_6_Q, 0.034981060905325004, 0.9446708229511861, 1.65602148286124e-13, True),
    ('force:minimax:6', 'minimax[6/6]', 'force', 6, FORCE_MINIMAX_6_P, FORCE_MINIMAX_6_Q, 0.00036702887494905004, 2.1685489140577485, 5.100697902457779e-12, True),
    ('force:pade:7', 'pade[7/7]', 'force', 7, FORCE_PADE_7_P, FORCE_PADE_7_Q, 0.026237339347364, 0.9489941464130301, 4.549657123222232e-13, True),
    ('force:minimax:7', 'minimax[7/7]', 'force', 7, FORCE_MINIMAX_7_P, FORCE_MINIMAX_7_Q, 0.00012089389907089001, 0.7639554821722621, 8.723867036789109e-11, True),
    ('moment:pade:1', 'pade[0/1]', 'moment', 1, MOMENT_PADE_1_P, MOMENT_PADE_1_Q, 0.47853206091024003, 0.5391868424390585, 2.1259542666891052e-15, True),
    ('moment:pade:2', 'pade[1/2]', 'moment', 2, MOMENT_PADE_2_P, MOMENT_PADE_2_Q, 0.3182364503967, 0.5787661056195164, 3.3868866173928955e-15, True),
    ('moment:minimax:2', 'minimax[1/2]', 'moment', 2, MOMENT_MINIMAX_2_P, MOMENT_MINIMAX_2_Q, 0.14918509963934, 1.8725846015527747, 3.363678302587701e-15, True),
    ('moment:pade:3', 'pade[2/3]', 'moment', 3, MOMENT_PADE_3_P, MOMENT_PADE_3_Q, 0.22415302160167003, 0.6178983762448519, 5.433312203364876e-15, True),
    ('moment:minimax:3', 'minimax[2/3]', 'moment', 3, MOMENT_MINIMAX_3_P, MOMENT_MINIMAX_3_Q, 0.026484181506213, 0.7237952299530294, 1.749706400255272e-14, True),
    ('moment:pade:4', 'pade[3/4]', 'moment', 4, MOMENT_PADE_4_P, MOMENT_PADE_4_Q, 0.17201414843446, 0.6471902688265969, 8.794785618010634e-15, True),
    ('moment:minimax:4', 'minimax[3/4]', 'moment', 4, MOMENT_MINIMAX_4_P, MOMENT_MINIMAX_4_Q, 0.0097866083999451, 0.5129369182273373, 1.0072498439713098e-13, True),
    ('moment:pade:5', 'pade[4/5]', 'moment', 5, MOMENT_PADE_5_P, MOMENT_PADE_5_Q, 0.13423344030973, 0.6739864239671219, 2.0001183769373985e-14, True),
    ('moment:minimax:5', 'minimax[4/5]', 'moment', 5, MOMENT_MINIMAX_5_P, MOMENT_MINIMAX_5_Q, 0.0026897562175858002, 2.0921842082147495, 9.522158895291671e-13, True),
    ('moment:pade:6', 'pade[5/6]', 'moment', 6, MOMENT_PADE_6_P, MOMENT_PADE_6_Q, 0.045821545697365004, 2.66773273446394, 9.146178005804827e-12, True),
    ('moment:minimax:6', 'minimax[5/6]', 'moment', 6, MOMENT_MINIMAX_6_P, MOMENT_MINIMAX_6_Q, 0.0011150084068649, 0.5700858308266238, 8.650508945262207e-12, True),
    ('moment:pade:7', 'pade[6/7]', 'moment', 7, MOMENT_PADE_7_P, MOMENT_PADE_7_Q, 0.089815792452512, 0.7148934207073502, 1.055962834362786e-13, True),
    ('moment:minimax:7', 'minimax[6/7]', 'moment', 7, MOMENT_MINIMAX_7_P, MOMENT_MINIMAX_7_Q, 0.00038318290134546005, 0.8199899279568126, 1.205881594871055e-10, True),
)


@jit
def force_pade_1_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_PADE_1_P[0]) / (FORCE_PADE_1_Q[0] + t * (FORCE_PADE_1_Q[1])), 1.0)
    return bad


def force_pade_1_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_PADE_1_P[0]) / (FORCE_PADE_1_Q[0] + t * (FORCE_PADE_1_Q[1])), 1.0)


@jit
def force_minimax_1_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_MINIMAX_1_P[0]) / (FORCE_MINIMAX_1_Q[0] + t * (FORCE_MINIMAX_1_Q[1])), 1.0)
    return bad


def force_minimax_1_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_MINIMAX_1_P[0]) / (FORCE_MINIMAX_1_Q[0] + t * (FORCE_MINIMAX_1_Q[1])), 1.0)


@jit
def force_pade_2_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_PADE_2_P[0] + t * (FORCE_PADE_2_P[1])) / (FORCE_PADE_2_Q[0] + t * (FORCE_PADE_2_Q[1] + t * (FORCE_PADE_2_Q[2]))), 1.0)
    return bad


def force_pade_2_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_PADE_2_P[0] + t * (FORCE_PADE_2_P[1])) / (FORCE_PADE_2_Q[0] + t * (FORCE_PADE_2_Q[1] + t * (FORCE_PADE_2_Q[2]))), 1.0)


@jit
def force_minimax_2_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_MINIMAX_2_P[0] + t * (FORCE_MINIMAX_2_P[1])) / (FORCE_MINIMAX_2_Q[0] + t * (FORCE_MINIMAX_2_Q[1] + t * (FORCE_MINIMAX_2_Q[2]))), 1.0)
    return bad


def force_minimax_2_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_MINIMAX_2_P[0] + t * (FORCE_MINIMAX_2_P[1])) / (FORCE_MINIMAX_2_Q[0] + t * (FORCE_MINIMAX_2_Q[1] + t * (FORCE_MINIMAX_2_Q[2]))), 1.0)


@jit
def force_pade_3_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_PADE_3_P[0] + t * (FORCE_PADE_3_P[1] + t * (FORCE_PADE_3_P[2]))) / (FORCE_PADE_3_Q[0] + t * (FORCE_PADE_3_Q[1] + t * (FORCE_PADE_3_Q[2] + t * (FORCE_PADE_3_Q[3])))), 1.0)
    return bad


def force_pade_3_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_PADE_3_P[0] + t * (FORCE_PADE_3_P[1] + t * (FORCE_PADE_3_P[2]))) / (FORCE_PADE_3_Q[0] + t * (FORCE_PADE_3_Q[1] + t * (FORCE_PADE_3_Q[2] + t * (FORCE_PADE_3_Q[3])))), 1.0)


@jit
def force_minimax_3_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_MINIMAX_3_P[0] + t * (FORCE_MINIMAX_3_P[1] + t * (FORCE_MINIMAX_3_P[2]))) / (FORCE_MINIMAX_3_Q[0] + t * (FORCE_MINIMAX_3_Q[1] + t * (FORCE_MINIMAX_3_Q[2] + t * (FORCE_MINIMAX_3_Q[3])))), 1.0)
    return bad


def force_minimax_3_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_MINIMAX_3_P[0] + t * (FORCE_MINIMAX_3_P[1] + t * (FORCE_MINIMAX_3_P[2]))) / (FORCE_MINIMAX_3_Q[0] + t * (FORCE_MINIMAX_3_Q[1] + t * (FORCE_MINIMAX_3_Q[2] + t * (FORCE_MINIMAX_3_Q[3])))), 1.0)


@jit
def force_pade_4_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_PADE_4_P[0] + t * (FORCE_PADE_4_P[1] + t * (FORCE_PADE_4_P[2] + t * (FORCE_PADE_4_P[3])))) / (FORCE_PADE_4_Q[0] + t * (FORCE_PADE_4_Q[1] + t * (FORCE_PADE_4_Q[2] + t * (FORCE_PADE_4_Q[3] + t * (FORCE_PADE_4_Q[4]))))), 1.0)
    return bad


def force_pade_4_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_PADE_4_P[0] + t * (FORCE_PADE_4_P[1] + t * (FORCE_PADE_4_P[2] + t * (FORCE_PADE_4_P[3])))) / (FORCE_PADE_4_Q[0] + t * (FORCE_PADE_4_Q[1] + t * (FORCE_PADE_4_Q[2] + t * (FORCE_PADE_4_Q[3] + t * (FORCE_PADE_4_Q[4]))))), 1.0)


@jit
def force_minimax_4_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_MINIMAX_4_P[0] + t * (FORCE_MINIMAX_4_P[1] + t * (FORCE_MINIMAX_4_P[2] + t * (FORCE_MINIMAX_4_P[3])))) / (FORCE_MINIMAX_4_Q[0] + t * (FORCE_MINIMAX_4_Q[1] + t * (FORCE_MINIMAX_4_Q[2] + t * (FORCE_MINIMAX_4_Q[3] + t * (FORCE_MINIMAX_4_Q[4]))))), 1.0)
    return bad


def force_minimax_4_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_MINIMAX_4_P[0] + t * (FORCE_MINIMAX_4_P[1] + t * (FORCE_MINIMAX_4_P[2] + t * (FORCE_MINIMAX_4_P[3])))) / (FORCE_MINIMAX_4_Q[0] + t * (FORCE_MINIMAX_4_Q[1] + t * (FORCE_MINIMAX_4_Q[2] + t * (FORCE_MINIMAX_4_Q[3] + t * (FORCE_MINIMAX_4_Q[4]))))), 1.0)


@jit
def force_pade_5_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_PADE_5_P[0] + t * (FORCE_PADE_5_P[1] + t * (FORCE_PADE_5_P[2] + t * (FORCE_PADE_5_P[3] + t * (FORCE_PADE_5_P[4]))))) / (FORCE_PADE_5_Q[0] + t * (FORCE_PADE_5_Q[1] + t * (FORCE_PADE_5_Q[2] + t * (FORCE_PADE_5_Q[3] + t * (FORCE_PADE_5_Q[4] + t * (FORCE_PADE_5_Q[5])))))), 1.0)
    return bad


def force_pade_5_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_PADE_5_P[0] + t * (FORCE_PADE_5_P[1] + t * (FORCE_PADE_5_P[2] + t * (FORCE_PADE_5_P[3] + t * (FORCE_PADE_5_P[4]))))) / (FORCE_PADE_5_Q[0] + t * (FORCE_PADE_5_Q[1] + t * (FORCE_PADE_5_Q[2] + t * (FORCE_PADE_5_Q[3] + t * (FORCE_PADE_5_Q[4] + t * (FORCE_PADE_5_Q[5])))))), 1.0)


@jit
def force_minimax_5_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_MINIMAX_5_P[0] + t * (FORCE_MINIMAX_5_P[1] + t * (FORCE_MINIMAX_5_P[2] + t * (FORCE_MINIMAX_5_P[3] + t * (FORCE_MINIMAX_5_P[4]))))) / (FORCE_MINIMAX_5_Q[0] + t * (FORCE_MINIMAX_5_Q[1] + t * (FORCE_MINIMAX_5_Q[2] + t * (FORCE_MINIMAX_5_Q[3] + t * (FORCE_MINIMAX_5_Q[4] + t * (FORCE_MINIMAX_5_Q[5])))))), 1.0)
    return bad


def force_minimax_5_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_MINIMAX_5_P[0] + t * (FORCE_MINIMAX_5_P[1] + t * (FORCE_MINIMAX_5_P[2] + t * (FORCE_MINIMAX_5_P[3] + t * (FORCE_MINIMAX_5_P[4]))))) / (FORCE_MINIMAX_5_Q[0] + t * (FORCE_MINIMAX_5_Q[1] + t * (FORCE_MINIMAX_5_Q[2] + t * (FORCE_MINIMAX_5_Q[3] + t * (FORCE_MINIMAX_5_Q[4] + t * (FORCE_MINIMAX_5_Q[5])))))), 1.0)


@jit
def force_pade_6_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_PADE_6_P[0] + t * (FORCE_PADE_6_P[1] + t * (FORCE_PADE_6_P[2] + t * (FORCE_PADE_6_P[3] + t * (FORCE_PADE_6_P[4] + t * (FORCE_PADE_6_P[5])))))) / (FORCE_PADE_6_Q[0] + t * (FORCE_PADE_6_Q[1] + t * (FORCE_PADE_6_Q[2] + t * (FORCE_PADE_6_Q[3] + t * (FORCE_PADE_6_Q[4] + t * (FORCE_PADE_6_Q[5] + t * (FORCE_PADE_6_Q[6]))))))), 1.0)
    return bad


def force_pade_6_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_PADE_6_P[0] + t * (FORCE_PADE_6_P[1] + t * (FORCE_PADE_6_P[2] + t * (FORCE_PADE_6_P[3] + t * (FORCE_PADE_6_P[4] + t * (FORCE_PADE_6_P[5])))))) / (FORCE_PADE_6_Q[0] + t * (FORCE_PADE_6_Q[1] + t * (FORCE_PADE_6_Q[2] + t * (FORCE_PADE_6_Q[3] + t * (FORCE_PADE_6_Q[4] + t * (FORCE_PADE_6_Q[5] + t * (FORCE_PADE_6_Q[6]))))))), 1.0)


@jit
def force_minimax_6_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_MINIMAX_6_P[0] + t * (FORCE_MINIMAX_6_P[1] + t * (FORCE_MINIMAX_6_P[2] + t * (FORCE_MINIMAX_6_P[3] + t * (FORCE_MINIMAX_6_P[4] + t * (FORCE_MINIMAX_6_P[5])))))) / (FORCE_MINIMAX_6_Q[0] + t * (FORCE_MINIMAX_6_Q[1] + t * (FORCE_MINIMAX_6_Q[2] + t * (FORCE_MINIMAX_6_Q[3] + t * (FORCE_MINIMAX_6_Q[4] + t * (FORCE_MINIMAX_6_Q[5] + t * (FORCE_MINIMAX_6_Q[6]))))))), 1.0)
    return bad


def force_minimax_6_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_MINIMAX_6_P[0] + t * (FORCE_MINIMAX_6_P[1] + t * (FORCE_MINIMAX_6_P[2] + t * (FORCE_MINIMAX_6_P[3] + t * (FORCE_MINIMAX_6_P[4] + t * (FORCE_MINIMAX_6_P[5])))))) / (FORCE_MINIMAX_6_Q[0] + t * (FORCE_MINIMAX_6_Q[1] + t * (FORCE_MINIMAX_6_Q[2] + t * (FORCE_MINIMAX_6_Q[3] + t * (FORCE_MINIMAX_6_Q[4] + t * (FORCE_MINIMAX_6_Q[5] + t * (FORCE_MINIMAX_6_Q[6]))))))), 1.0)


@jit
def force_pade_7_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_PADE_7_P[0] + t * (FORCE_PADE_7_P[1] + t * (FORCE_PADE_7_P[2] + t * (FORCE_PADE_7_P[3] + t * (FORCE_PADE_7_P[4] + t * (FORCE_PADE_7_P[5] + t * (FORCE_PADE_7_P[6]))))))) / (FORCE_PADE_7_Q[0] + t * (FORCE_PADE_7_Q[1] + t * (FORCE_PADE_7_Q[2] + t * (FORCE_PADE_7_Q[3] + t * (FORCE_PADE_7_Q[4] + t * (FORCE_PADE_7_Q[5] + t * (FORCE_PADE_7_Q[6] + t * (FORCE_PADE_7_Q[7])))))))), 1.0)
    return bad


def force_pade_7_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_PADE_7_P[0] + t * (FORCE_PADE_7_P[1] + t * (FORCE_PADE_7_P[2] + t * (FORCE_PADE_7_P[3] + t * (FORCE_PADE_7_P[4] + t * (FORCE_PADE_7_P[5] + t * (FORCE_PADE_7_P[6]))))))) / (FORCE_PADE_7_Q[0] + t * (FORCE_PADE_7_Q[1] + t * (FORCE_PADE_7_Q[2] + t * (FORCE_PADE_7_Q[3] + t * (FORCE_PADE_7_Q[4] + t * (FORCE_PADE_7_Q[5] + t * (FORCE_PADE_7_Q[6] + t * (FORCE_PADE_7_Q[7])))))))), 1.0)


@jit
def force_minimax_7_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        xc = min(x, 1e300)
        t = xc / (1.0 + xc)
        w = t
        out[i] = min(w * (FORCE_MINIMAX_7_P[0] + t * (FORCE_MINIMAX_7_P[1] + t * (FORCE_MINIMAX_7_P[2] + t * (FORCE_MINIMAX_7_P[3] + t * (FORCE_MINIMAX_7_P[4] + t * (FORCE_MINIMAX_7_P[5] + t * (FORCE_MINIMAX_7_P[6]))))))) / (FORCE_MINIMAX_7_Q[0] + t * (FORCE_MINIMAX_7_Q[1] + t * (FORCE_MINIMAX_7_Q[2] + t * (FORCE_MINIMAX_7_Q[3] + t * (FORCE_MINIMAX_7_Q[4] + t * (FORCE_MINIMAX_7_Q[5] + t * (FORCE_MINIMAX_7_Q[6] + t * (FORCE_MINIMAX_7_Q[7])))))))), 1.0)
    return bad


def force_minimax_7_array(k):
    kc = np.minimum(k, 1e300)
    t = kc / (1.0 + kc)
    w = t
    return np.minimum(w * (FORCE_MINIMAX_7_P[0] + t * (FORCE_MINIMAX_7_P[1] + t * (FORCE_MINIMAX_7_P[2] + t * (FORCE_MINIMAX_7_P[3] + t * (FORCE_MINIMAX_7_P[4] + t * (FORCE_MINIMAX_7_P[5] + t * (FORCE_MINIMAX_7_P[6]))))))) / (FORCE_MINIMAX_7_Q[0] + t * (FORCE_MINIMAX_7_Q[1] + t * (FORCE_MINIMAX_7_Q[2] + t * (FORCE_MINIMAX_7_Q[3] + t * (FORCE_MINIMAX_7_Q[4] + t * (FORCE_MINIMAX_7_Q[5] + t * (FORCE_MINIMAX_7_Q[6] + t * (FORCE_MINIMAX_7_Q[7])))))))), 1.0)


@jit
def moment_pade_1_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_PADE_1_P[0]) / (MOMENT_PADE_1_Q[0] + t * (MOMENT_PADE_1_Q[1]))
    return bad


def moment_pade_1_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_PADE_1_P[0]) / (MOMENT_PADE_1_Q[0] + t * (MOMENT_PADE_1_Q[1]))


@jit
def moment_pade_2_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_PADE_2_P[0] + t * (MOMENT_PADE_2_P[1])) / (MOMENT_PADE_2_Q[0] + t * (MOMENT_PADE_2_Q[1] + t * (MOMENT_PADE_2_Q[2])))
    return bad


def moment_pade_2_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_PADE_2_P[0] + t * (MOMENT_PADE_2_P[1])) / (MOMENT_PADE_2_Q[0] + t * (MOMENT_PADE_2_Q[1] + t * (MOMENT_PADE_2_Q[2])))


@jit
def moment_minimax_2_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_MINIMAX_2_P[0] + t * (MOMENT_MINIMAX_2_P[1])) / (MOMENT_MINIMAX_2_Q[0] + t * (MOMENT_MINIMAX_2_Q[1] + t * (MOMENT_MINIMAX_2_Q[2])))
    return bad


def moment_minimax_2_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_MINIMAX_2_P[0] + t * (MOMENT_MINIMAX_2_P[1])) / (MOMENT_MINIMAX_2_Q[0] + t * (MOMENT_MINIMAX_2_Q[1] + t * (MOMENT_MINIMAX_2_Q[2])))


@jit
def moment_pade_3_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_PADE_3_P[0] + t * (MOMENT_PADE_3_P[1] + t * (MOMENT_PADE_3_P[2]))) / (MOMENT_PADE_3_Q[0] + t * (MOMENT_PADE_3_Q[1] + t * (MOMENT_PADE_3_Q[2] + t * (MOMENT_PADE_3_Q[3]))))
    return bad


def moment_pade_3_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_PADE_3_P[0] + t * (MOMENT_PADE_3_P[1] + t * (MOMENT_PADE_3_P[2]))) / (MOMENT_PADE_3_Q[0] + t * (MOMENT_PADE_3_Q[1] + t * (MOMENT_PADE_3_Q[2] + t * (MOMENT_PADE_3_Q[3]))))


@jit
def moment_minimax_3_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_MINIMAX_3_P[0] + t * (MOMENT_MINIMAX_3_P[1] + t * (MOMENT_MINIMAX_3_P[2]))) / (MOMENT_MINIMAX_3_Q[0] + t * (MOMENT_MINIMAX_3_Q[1] + t * (MOMENT_MINIMAX_3_Q[2] + t * (MOMENT_MINIMAX_3_Q[3]))))
    return bad


def moment_minimax_3_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_MINIMAX_3_P[0] + t * (MOMENT_MINIMAX_3_P[1] + t * (MOMENT_MINIMAX_3_P[2]))) / (MOMENT_MINIMAX_3_Q[0] + t * (MOMENT_MINIMAX_3_Q[1] + t * (MOMENT_MINIMAX_3_Q[2] + t * (MOMENT_MINIMAX_3_Q[3]))))


@jit
def moment_pade_4_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_PADE_4_P[0] + t * (MOMENT_PADE_4_P[1] + t * (MOMENT_PADE_4_P[2] + t * (MOMENT_PADE_4_P[3])))) / (MOMENT_PADE_4_Q[0] + t * (MOMENT_PADE_4_Q[1] + t * (MOMENT_PADE_4_Q[2] + t * (MOMENT_PADE_4_Q[3] + t * (MOMENT_PADE_4_Q[4])))))
    return bad


def moment_pade_4_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_PADE_4_P[0] + t * (MOMENT_PADE_4_P[1] + t * (MOMENT_PADE_4_P[2] + t * (MOMENT_PADE_4_P[3])))) / (MOMENT_PADE_4_Q[0] + t * (MOMENT_PADE_4_Q[1] + t * (MOMENT_PADE_4_Q[2] + t * (MOMENT_PADE_4_Q[3] + t * (MOMENT_PADE_4_Q[4])))))


@jit
def moment_minimax_4_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_MINIMAX_4_P[0] + t * (MOMENT_MINIMAX_4_P[1] + t * (MOMENT_MINIMAX_4_P[2] + t * (MOMENT_MINIMAX_4_P[3])))) / (MOMENT_MINIMAX_4_Q[0] + t * (MOMENT_MINIMAX_4_Q[1] + t * (MOMENT_MINIMAX_4_Q[2] + t * (MOMENT_MINIMAX_4_Q[3] + t * (MOMENT_MINIMAX_4_Q[4])))))
    return bad


def moment_minimax_4_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_MINIMAX_4_P[0] + t * (MOMENT_MINIMAX_4_P[1] + t * (MOMENT_MINIMAX_4_P[2] + t * (MOMENT_MINIMAX_4_P[3])))) / (MOMENT_MINIMAX_4_Q[0] + t * (MOMENT_MINIMAX_4_Q[1] + t * (MOMENT_MINIMAX_4_Q[2] + t * (MOMENT_MINIMAX_4_Q[3] + t * (MOMENT_MINIMAX_4_Q[4])))))


@jit
def moment_pade_5_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_PADE_5_P[0] + t * (MOMENT_PADE_5_P[1] + t * (MOMENT_PADE_5_P[2] + t * (MOMENT_PADE_5_P[3] + t * (MOMENT_PADE_5_P[4]))))) / (MOMENT_PADE_5_Q[0] + t * (MOMENT_PADE_5_Q[1] + t * (MOMENT_PADE_5_Q[2] + t * (MOMENT_PADE_5_Q[3] + t * (MOMENT_PADE_5_Q[4] + t * (MOMENT_PADE_5_Q[5]))))))
    return bad


def moment_pade_5_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_PADE_5_P[0] + t * (MOMENT_PADE_5_P[1] + t * (MOMENT_PADE_5_P[2] + t * (MOMENT_PADE_5_P[3] + t * (MOMENT_PADE_5_P[4]))))) / (MOMENT_PADE_5_Q[0] + t * (MOMENT_PADE_5_Q[1] + t * (MOMENT_PADE_5_Q[2] + t * (MOMENT_PADE_5_Q[3] + t * (MOMENT_PADE_5_Q[4] + t * (MOMENT_PADE_5_Q[5]))))))


@jit
def moment_minimax_5_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_MINIMAX_5_P[0] + t * (MOMENT_MINIMAX_5_P[1] + t * (MOMENT_MINIMAX_5_P[2] + t * (MOMENT_MINIMAX_5_P[3] + t * (MOMENT_MINIMAX_5_P[4]))))) / (MOMENT_MINIMAX_5_Q[0] + t * (MOMENT_MINIMAX_5_Q[1] + t * (MOMENT_MINIMAX_5_Q[2] + t * (MOMENT_MINIMAX_5_Q[3] + t * (MOMENT_MINIMAX_5_Q[4] + t * (MOMENT_MINIMAX_5_Q[5]))))))
    return bad


def moment_minimax_5_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_MINIMAX_5_P[0] + t * (MOMENT_MINIMAX_5_P[1] + t * (MOMENT_MINIMAX_5_P[2] + t * (MOMENT_MINIMAX_5_P[3] + t * (MOMENT_MINIMAX_5_P[4]))))) / (MOMENT_MINIMAX_5_Q[0] + t * (MOMENT_MINIMAX_5_Q[1] + t * (MOMENT_MINIMAX_5_Q[2] + t * (MOMENT_MINIMAX_5_Q[3] + t * (MOMENT_MINIMAX_5_Q[4] + t * (MOMENT_MINIMAX_5_Q[5]))))))


@jit
def moment_pade_6_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_PADE_6_P[0] + t * (MOMENT_PADE_6_P[1] + t * (MOMENT_PADE_6_P[2] + t * (MOMENT_PADE_6_P[3] + t * (MOMENT_PADE_6_P[4] + t * (MOMENT_PADE_6_P[5])))))) / (MOMENT_PADE_6_Q[0] + t * (MOMENT_PADE_6_Q[1] + t * (MOMENT_PADE_6_Q[2] + t * (MOMENT_PADE_6_Q[3] + t * (MOMENT_PADE_6_Q[4] + t * (MOMENT_PADE_6_Q[5] + t * (MOMENT_PADE_6_Q[6])))))))
    return bad


def moment_pade_6_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_PADE_6_P[0] + t * (MOMENT_PADE_6_P[1] + t * (MOMENT_PADE_6_P[2] + t * (MOMENT_PADE_6_P[3] + t * (MOMENT_PADE_6_P[4] + t * (MOMENT_PADE_6_P[5])))))) / (MOMENT_PADE_6_Q[0] + t * (MOMENT_PADE_6_Q[1] + t * (MOMENT_PADE_6_Q[2] + t * (MOMENT_PADE_6_Q[3] + t * (MOMENT_PADE_6_Q[4] + t * (MOMENT_PADE_6_Q[5] + t * (MOMENT_PADE_6_Q[6])))))))


@jit
def moment_minimax_6_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_MINIMAX_6_P[0] + t * (MOMENT_MINIMAX_6_P[1] + t * (MOMENT_MINIMAX_6_P[2] + t * (MOMENT_MINIMAX_6_P[3] + t * (MOMENT_MINIMAX_6_P[4] + t * (MOMENT_MINIMAX_6_P[5])))))) / (MOMENT_MINIMAX_6_Q[0] + t * (MOMENT_MINIMAX_6_Q[1] + t * (MOMENT_MINIMAX_6_Q[2] + t * (MOMENT_MINIMAX_6_Q[3] + t * (MOMENT_MINIMAX_6_Q[4] + t * (MOMENT_MINIMAX_6_Q[5] + t * (MOMENT_MINIMAX_6_Q[6])))))))
    return bad


def moment_minimax_6_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_MINIMAX_6_P[0] + t * (MOMENT_MINIMAX_6_P[1] + t * (MOMENT_MINIMAX_6_P[2] + t * (MOMENT_MINIMAX_6_P[3] + t * (MOMENT_MINIMAX_6_P[4] + t * (MOMENT_MINIMAX_6_P[5])))))) / (MOMENT_MINIMAX_6_Q[0] + t * (MOMENT_MINIMAX_6_Q[1] + t * (MOMENT_MINIMAX_6_Q[2] + t * (MOMENT_MINIMAX_6_Q[3] + t * (MOMENT_MINIMAX_6_Q[4] + t * (MOMENT_MINIMAX_6_Q[5] + t * (MOMENT_MINIMAX_6_Q[6])))))))


@jit
def moment_pade_7_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_PADE_7_P[0] + t * (MOMENT_PADE_7_P[1] + t * (MOMENT_PADE_7_P[2] + t * (MOMENT_PADE_7_P[3] + t * (MOMENT_PADE_7_P[4] + t * (MOMENT_PADE_7_P[5] + t * (MOMENT_PADE_7_P[6]))))))) / (MOMENT_PADE_7_Q[0] + t * (MOMENT_PADE_7_Q[1] + t * (MOMENT_PADE_7_Q[2] + t * (MOMENT_PADE_7_Q[3] + t * (MOMENT_PADE_7_Q[4] + t * (MOMENT_PADE_7_Q[5] + t * (MOMENT_PADE_7_Q[6] + t * (MOMENT_PADE_7_Q[7]))))))))
    return bad


def moment_pade_7_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_PADE_7_P[0] + t * (MOMENT_PADE_7_P[1] + t * (MOMENT_PADE_7_P[2] + t * (MOMENT_PADE_7_P[3] + t * (MOMENT_PADE_7_P[4] + t * (MOMENT_PADE_7_P[5] + t * (MOMENT_PADE_7_P[6]))))))) / (MOMENT_PADE_7_Q[0] + t * (MOMENT_PADE_7_Q[1] + t * (MOMENT_PADE_7_Q[2] + t * (MOMENT_PADE_7_Q[3] + t * (MOMENT_PADE_7_Q[4] + t * (MOMENT_PADE_7_Q[5] + t * (MOMENT_PADE_7_Q[6] + t * (MOMENT_PADE_7_Q[7]))))))))


@jit
def moment_minimax_7_loop(k, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(k.size):
        x = k[i]
        if not x >= 0.0:
            bad += 1
        w = 1.0 / (1.0 + x)
        t = 1.0 - w
        out[i] = w * (MOMENT_MINIMAX_7_P[0] + t * (MOMENT_MINIMAX_7_P[1] + t * (MOMENT_MINIMAX_7_P[2] + t * (MOMENT_MINIMAX_7_P[3] + t * (MOMENT_MINIMAX_7_P[4] + t * (MOMENT_MINIMAX_7_P[5] + t * (MOMENT_MINIMAX_7_P[6]))))))) / (MOMENT_MINIMAX_7_Q[0] + t * (MOMENT_MINIMAX_7_Q[1] + t * (MOMENT_MINIMAX_7_Q[2] + t * (MOMENT_MINIMAX_7_Q[3] + t * (MOMENT_MINIMAX_7_Q[4] + t * (MOMENT_MINIMAX_7_Q[5] + t * (MOMENT_MINIMAX_7_Q[6] + t * (MOMENT_MINIMAX_7_Q[7]))))))))
    return bad


def moment_minimax_7_array(k):
    w = 1.0 / (1.0 + k)
    t = 1.0 - w
    return w * (MOMENT_MINIMAX_7_P[0] + t * (MOMENT_MINIMAX_7_P[1] + t * (MOMENT_MINIMAX_7_P[2] + t * (MOMENT_MINIMAX_7_P[3] + t * (MOMENT_MINIMAX_7_P[4] + t * (MOMENT_MINIMAX_7_P[5] + t * (MOMENT_MINIMAX_7_P[6]))))))) / (MOMENT_MINIMAX_7_Q[0] + t * (MOMENT_MINIMAX_7_Q[1] + t * (MOMENT_MINIMAX_7_Q[2] + t * (MOMENT_MINIMAX_7_Q[3] + t * (MOMENT_MINIMAX_7_Q[4] + t * (MOMENT_MINIMAX_7_Q[5] + t * (MOMENT_MINIMAX_7_Q[6] + t * (MOMENT_MINIMAX_7_Q[7]))))))))
