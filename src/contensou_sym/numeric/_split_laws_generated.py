"""Generated from contensou_sym.generate._split_ladder_data by contensou_sym.generate.split_laws.numeric_source(); do not edit.

LAWS rows: (key, name, quantity, degree, coefficients of P in z = y - centre, max_rel, k_at_max,
centre, proved); the kernel of a law is <key with ':' -> '_'>_loop / _array: k <= 1 the exact
polynomial, k > 1 F = P(y), M = P(y)/k with y = sqrt((k - 1)(k + 1))/k.  max_rel is the upper end
of the ball-arithmetic enclosure of the law's max relative error (PROVED), rounded up; k_at_max
the measured argmax; proved: max_rel is a proved bound.
PAIRS: (force degree, moment degree) with a kernel friction_split_<df>_<dm>_loop(k, out_f, out_m)
/ _array(k) -> (F, M) computing y once.
"""
# fmt: off
# ruff: noqa
import math

import numpy

from ._kernels import jit
from ._friction_generated import HERTZ_C_FORCE

# force, split law of degree 6: P(z), z = y - 1/2; entries c_0, ..., c_6
SPLIT_FORCE_6 = (
    0.9168865234822564,
    0.12422228209828347,
    0.09936872101539819,
    -0.02186441528399418,
    0.01553387590674477,
    -0.03726579359062829,
    -0.05843866042962177,
)
# force, split law of degree 7: P(z), z = y - 1/2; entries c_0, ..., c_7
SPLIT_FORCE_7 = (
    0.9170773564653792,
    0.12508993356496095,
    0.0979132814914159,
    -0.03504466325008883,
    0.0002672372569224727,
    -0.008971423565965366,
    0.013701615633526138,
    0.04217679349150288,
)
# force, split law of degree 8: P(z), z = y - 1/2; entries c_0, ..., c_8
SPLIT_FORCE_8 = (
    0.9170998320069368,
    0.12503434469766586,
    0.0969504847451046,
    -0.03598582308053594,
    0.007885954343991003,
    0.006983163095132708,
    0.004726468895887586,
    -0.003025308358848918,
    -0.030133633317364083,
)
# force, split law of degree 9: P(z), z = y - 1/2; entries c_0, ..., c_9
SPLIT_FORCE_9 = (
    0.9171001412061949,
    0.12500163827484775,
    0.09689629743562249,
    -0.03525516842287656,
    0.009608229387418862,
    0.003072072379916615,
    -0.008475784929226212,
    -0.0023269406088369127,
    -0.0014921859149796433,
    0.02139492659464654,
)
# force, split law of degree 10: P(z), z = y - 1/2; entries c_0, ..., c_10
SPLIT_FORCE_10 = (
    0.9170998142270745,
    0.12499925830286802,
    0.09692933007283043,
    -0.035135576933992045,
    0.009131598680838144,
    0.001253860389155101,
    -0.006772446871431539,
    0.007762912606168288,
    0.0010721135445251918,
    0.0030823231250090254,
    -0.015127770047523569,
)
# force, split law of degree 11: P(z), z = y - 1/2; entries c_0, ..., c_11
SPLIT_FORCE_11 = (
    0.9170997827356813,
    0.12499990311333208,
    0.09693447630387073,
    -0.035163120938591357,
    0.008980767491373314,
    0.0015253782256762773,
    -0.0051270835914848985,
    0.007295181780973582,
    -0.006366453445895016,
    -0.00045964200748890854,
    -0.003331306398837576,
    0.010665391457990628,
)
# force, split law of degree 12: P(z), z = y - 1/2; entries c_0, ..., c_12
SPLIT_FORCE_12 = (
    0.9170997872349113,
    0.12500001446831843,
    0.09693368302201855,
    -0.03517085981682092,
    0.009000331805415386,
    0.0016846639326156627,
    -0.005250765820773084,
    0.005907220774354189,
    -0.006545120269340906,
    0.004922120617334569,
    0.00018440842290180076,
    0.003018557141228639,
    -0.007503100061602328,
)
# force, split law of degree 13: P(z), z = y - 1/2; entries c_0, ..., c_13
SPLIT_FORCE_13 = (
    0.9170997881600216,
    0.12500000343036058,
    0.09693345122690167,
    -0.0351701179139167,
    0.0090100512178019,
    0.0016734087702464226,
    -0.005404561197695425,
    0.005931957832283565,
    -0.00541933515507342,
    0.00540268896383464,
    -0.0036675137107755077,
    -7.519257500511956e-05,
    -0.002519669855152499,
    0.005269558081360649,
)
# force, split law of degree 14: P(z), z = y - 1/2; entries c_0, ..., c_14
SPLIT_FORCE_14 = (
    0.9170997881011601,
    0.12499999973639825,
    0.09693346639679175,
    -0.0351697452251884,
    0.009009524346863132,
    0.0016624563437814717,
    -0.0054007368412460986,
    0.0060725451046795345,
    -0.0053825001889736416,
    0.004511890864703211,
    -0.00425538167001638,
    0.0026635771501296803,
    4.123626574680905e-05,
    0.0020069817205627806,
    -0.0036958658602215364,
)
# force, split law of degree 15: P(z), z = y - 1/2; entries c_0, ..., c_15
SPLIT_FORCE_15 = (
    0.917099788076874,
    0.12499999989124587,
    0.09693347508858285,
    -0.035169758752871066,
    0.009009011704220339,
    0.0016626652621542825,
    -0.005389261295569207,
    0.006074724448089593,
    -0.0055063148016684035,
    0.004440346024893365,
    -0.0035624127015621344,
    0.0032540169541569065,
    -0.0018977087450026326,
    -3.7100599212784305e-05,
    -0.0015514513992629865,
    0.0025891902005148793,
)
# force, split law of degree 16: P(z), z = y - 1/2; entries c_0, ..., c_16
SPLIT_FORCE_16 = (
    0.9170997880774583,
    0.1250000000041458,
    0.09693347491061868,
    -0.03516977444480886,
    0.009009016477487142,
    0.0016633000257445729,
    -0.005389110437685836,
    0.006063315193662451,
    -0.0055129350431754355,
    0.004546460045492138,
    -0.0034745658943360564,
    0.0027216129350494953,
    -0.0024388882321144468,
    0.001331572336000021,
    4.1656203451802296e-05,
    0.0011748610887886938,
    -0.0018121247562464936,
)
# force, split law of degree 17: P(z), z = y - 1/2; entries c_0, ..., c_17
SPLIT_FORCE_17 = (
    0.9170997880780867,
    0.12500000000332412,
    0.09693347460751485,
    -0.03516977445839059,
    0.009009040506234533,
    0.0016633106064396224,
    -0.005389838945510157,
    0.006062812535968133,
    -0.0055020337993767,
    0.004556057907614937,
    -0.0035636261251735433,
    0.0026294887538297783,
    -0.0020337378865255443,
    0.0018020442751883836,
    -0.0009224434609898063,
    -4.618563334103692e-05,
    -0.000876500132725711,
    0.0012671900803515417,
)
# force, split law of degree 18: P(z), z = y - 1/2; entries c_0, ..., c_18
SPLIT_FORCE_18 = (
    0.917099788078089,
    0.12499999999996204,
    0.09693347460441104,
    -0.03516977384344817,
    0.009009041041396718,
    0.0016632777668604613,
    -0.005389869733594284,
    0.006063601881000364,
    -0.005501221952718031,
    0.004545962854675865,
    -0.0035749536167852917,
    0.0027029980648443377,
    -0.0019447404823645885,
    0.0014960745157795465,
    -0.001317569694279012,
    0.0006318681326516536,
    4.792234001176361e-05,
    0.0006465955382945975,
    -0.0008854544400881731,
)
# force, split law of degree 19: P(z), z = y - 1/2; entries c_0, ..., c_19
SPLIT_FORCE_19 = (
    0.9170997880780726,
    0.12499999999989977,
    0.09693347461461266,
    -0.03516977382601991,
    0.009009039995877634,
    0.0016632763259343884,
    -0.005389828459634643,
    0.006063655420056018,
    -0.0055020394116402655,
    0.004544904382243886,
    -0.003565839051523979,
    0.0027150627096172546,
    -0.00200458809715095,
    0.0014143797224646525,
    -0.0010879455017987504,
    0.0009557316639723,
    -0.0004283758349549877,
    -4.6686904572020214e-05,
    -0.0004728448801310416,
    0.0006182930554467714,
)
# force, split law of degree 20: P(z), z = y - 1/2; entries c_0, ..., c_20
SPLIT_FORCE_20 = (
    0.9170997880780721,
    0.12499999999999907,
    0.09693347461496173,
    -0.0351697738490903,
    0.00900903994678015,
    0.001663277896915052,
    -0.005389825744543279,
    0.006063606787924272,
    -0.005502115913850902,
    0.004545720592431116,
    -0.0035646043387912853,
    0.002707004433973685,
    -0.0020166486715320936,
    0.001462547049401001,
    -0.0010155520475317102,
    0.0007843108002582195,
    -0.0006890528532169694,
    0.0002875618351350241,
    4.322524086209023e-05,
    0.0003433865031141749,
    -0.0004314724768461983,
)
# force, split law of degree 21: P(z), z = y - 1/2; entries c_0, ..., c_21
SPLIT_FORCE_21 = (
    0.9170997880780726,
    0.125000000000003,
    0.09693347461462515,
    -0.03516977385025722,
    0.009009039990024333,
    0.0016632780007082802,
    -0.005389827897649572,
    0.006063602505541389,
    -0.005502061481787873,
    0.0045458182754453515,
    -0.0035653950767871607,
    0.002705662776948128,
    -0.0020096494936613723,
    0.0014740857904011046,
    -0.0010539391572455734,
    0.0007218083853850601,
    -0.0005616612117537383,
    0.000494440505426838,
    -0.00019114845924903662,
    -3.8449024090257516e-05,
    -0.00024796625250385297,
    0.0003009295481919176,
)
# force, split law of degree 22: P(z), z = y - 1/2; entries c_0, ..., c_22
SPLIT_FORCE_22 = (
    0.9170997880780726,
    0.12500000000000008,
    0.09693347461460687,
    -0.035169773849416594,
    0.009009039992944647,
    0.0016632779297076773,
    -0.005389828082083276,
    0.00606360525294128,
    -0.005502055453272019,
    0.004545759855106438,
    -0.003565510684789698,
    0.002706409633767782,
    -0.0020082632883734663,
    0.0014680982350514084,
    -0.001064623957488831,
    0.0007521411604493553,
    -0.0005087758905584754,
    0.00040014282927782423,
    -0.00035348314072873387,
    0.0001257792408237196,
    3.3134068275752786e-05,
    0.00017822659740454104,
    -0.00020977252791808218,
)
# force, split law of degree 23: P(z), z = y - 1/2; entries c_0, ..., c_23
SPLIT_FORCE_23 = (
    0.9170997880780726,
    0.12499999999999992,
    0.09693347461461783,
    -0.03516977384935813,
    0.009009039991220599,
    0.0016632779236712423,
    -0.00538982797654054,
    0.006063605543421403,
    -0.005502058763737474,
    0.004545752032083326,
    -0.003565450138244472,
    0.0027065390065814762,
    -0.002008953567898896,
    0.0014667197746990727,
    -0.0010595689822846355,
    0.0007617859864506746,
    -0.0005325653797368247,
    0.00035611341829114984,
    -0.0002839256679186737,
    0.00025197890985041623,
    -8.187309368465493e-05,
    -2.7837300054355187e-05,
    -0.00012759989078103232,
    0.0001461574103605897,
)
# moment, k <= 1: c = 3*pi/128 of c k^0 E(v)
HERTZ_C_MOMENT = (
    0.07363107781851078,
)
# moment, split law of degree 6: P(z), z = y - 1/2; entries c_0, ..., c_6
SPLIT_MOMENT_6 = (
    0.21389546340579532,
    -0.02334866255689709,
    -0.013804915403826098,
    -0.001611717638604682,
    -0.01404268439170658,
    0.04573373617625479,
    0.05632319663417818,
)
# moment, split law of degree 7: P(z), z = y - 1/2; entries c_0, ..., c_7
SPLIT_MOMENT_7 = (
    0.21368018639222527,
    -0.024344011602552906,
    -0.012295519171990052,
    0.012925623619488359,
    0.003179476693898097,
    0.015139828880850113,
    -0.022938058549133535,
    -0.04651949202589773,
)
# moment, split law of degree 8: P(z), z = y - 1/2; entries c_0, ..., c_8
SPLIT_MOMENT_8 = (
    0.21365014096592494,
    -0.024283219578834347,
    -0.01107625863432479,
    0.014236137027533223,
    -0.006198377388018776,
    -0.005106791282396347,
    -0.012437094089643748,
    0.00960808458038253,
    0.03770076219501489,
)
# moment, split law of degree 9: P(z), z = y - 1/2; entries c_0, ..., c_9
SPLIT_MOMENT_9 = (
    0.21364938693192756,
    -0.02423643109521832,
    -0.010986195663386532,
    0.013222842050994624,
    -0.008729150045246926,
    0.00015744587288078743,
    0.0062438988800462775,
    0.009284097633448186,
    -0.0021018446048089406,
    -0.030058820003930134,
)
# moment, split law of degree 10: P(z), z = y - 1/2; entries c_0, ..., c_10
SPLIT_MOMENT_10 = (
    0.21364989476903193,
    -0.024232104883544856,
    -0.011036896697248357,
    0.013022218993892887,
    -0.008015788166857012,
    0.003073128106558465,
    0.0038276652346776303,
    -0.006499837070848645,
    -0.006645659204263724,
    -0.0018416314594806853,
    0.023639275980502084,
)
# moment, split law of degree 11: P(z), z = y - 1/2; entries c_0, ..., c_11
SPLIT_MOMENT_11 = (
    0.21364995664058023,
    -0.024233168171441756,
    -0.011046526326569496,
    0.013067098235957128,
    -0.007744775207902162,
    0.0026457759355840533,
    0.0009517110317347913,
    -0.005921993335182672,
    0.00611858714161866,
    0.004678935857090183,
    0.0036545571117112935,
    -0.018377509256597542,
)
# moment, split law of degree 12: P(z), z = y - 1/2; entries c_0, ..., c_12
SPLIT_MOMENT_12 = (
    0.2136499489096816,
    -0.02423339620320578,
    -0.011045158452721318,
    0.0130824586442753,
    -0.007777787240920958,
    0.0023377235458920563,
    0.001141762216897311,
    -0.003289779246076357,
    0.0066530043713320195,
    -0.005380084705171008,
    -0.00329041441173291,
    -0.004240259496058848,
    0.014147977961017,
)
# moment, split law of degree 13: P(z), z = y - 1/2; entries c_0, ..., c_13
SPLIT_MOMENT_13 = (
    0.21364994686076974,
    -0.024233376752858575,
    -0.011044656975754472,
    0.013081163597439239,
    -0.007798362320834904,
    0.0023560556405745553,
    0.0014613581998423094,
    -0.0032986144248563997,
    0.004348175134707652,
    -0.006529056472010058,
    0.004502978303007983,
    0.0023356390947945646,
    0.004159632366454149,
    -0.010801151552808294,
)
# moment, split law of degree 14: P(z), z = y - 1/2; entries c_0, ..., c_14
SPLIT_MOMENT_14 = (
    0.21364994696106782,
    -0.024233368130889162,
    -0.01104468296790966,
    0.013080308743273638,
    -0.007797518865471558,
    0.0023807771320838184,
    0.0014580745794329278,
    -0.0036115195110854813,
    0.004228216250148896,
    -0.004569706441075976,
    0.005937464663172657,
    -0.0036295676990498447,
    -0.0016852056629926742,
    -0.003752646101215952,
    0.008186668083682362,
)
# moment, split law of degree 15: P(z), z = y - 1/2; entries c_0, ..., c_15
SPLIT_MOMENT_15 = (
    0.21364994702175213,
    -0.024233368363772902,
    -0.011044704388199166,
    0.01308032716132724,
    -0.007796272250995487,
    0.0023806887714927514,
    0.0014305124424843568,
    -0.003622008730935778,
    0.004522325066096415,
    -0.0043654902425328485,
    0.0043071527095145164,
    -0.005140358433249406,
    0.0028388902828732398,
    0.0012405940725145651,
    0.0032184284269866207,
    -0.006166048907948191,
)
# moment, split law of degree 16: P(z), z = y - 1/2; entries c_0, ..., c_16
SPLIT_MOMENT_16 = (
    0.2136499470212581,
    -0.024233368660676484,
    -0.011044704290677812,
    0.013080367981839163,
    -0.007796263329631379,
    0.0023790547561639377,
    0.001429653087077293,
    -0.0035929259643630853,
    0.00454435350777333,
    -0.004633572449129551,
    0.004054239715629357,
    -0.0038060023904979185,
    0.0042997808916170645,
    -0.0021656329461358353,
    -0.0009324982544327404,
    -0.002667869189611183,
    0.004618480142375152,
)
# moment, split law of degree 17: P(z), z = y - 1/2; entries c_0, ..., c_17
SPLIT_MOMENT_17 = (
    0.2136499470195045,
    -0.02423336866353723,
    -0.011044703452181007,
    0.013080368726201675,
    -0.0077963292272051005,
    0.002378997323352654,
    0.0014316342350663767,
    -0.0035910427505804654,
    0.0045149429813544995,
    -0.004664481899945627,
    0.004292753281856895,
    -0.003531373062840468,
    0.0032219894352564305,
    -0.0035065852222134057,
    0.0016167842474183616,
    0.0007143739145850835,
    0.0021578378754710066,
    -0.0034423678327706255,
)
# moment, split law of degree 18: P(z), z = y - 1/2; entries c_0, ..., c_18
SPLIT_MOMENT_18 = (
    0.21364994701946688,
    -0.024233368653695762,
    -0.011044703428310952,
    0.013080366938805979,
    -0.007796331952525988,
    0.0023790921059712493,
    0.0014317589239885879,
    -0.0035933054128843792,
    0.004512062749763284,
    -0.004635733247307957,
    0.0043298423918352825,
    -0.0037394304111527414,
    0.0029451094772004333,
    -0.002645492448362808,
    0.0028047531590878454,
    -0.001183957047160532,
    -0.0005558620381309315,
    -0.0017131368365629522,
    0.002554530725159091,
)
# moment, split law of degree 19: P(z), z = y - 1/2; entries c_0, ..., c_19
SPLIT_MOMENT_19 = (
    0.21364994701951737,
    -0.024233368653325763,
    -0.011044703459598702,
    0.013080366852814865,
    -0.007796328764377719,
    0.0023790982541153525,
    0.001431633788402439,
    -0.003593510946050689,
    0.004514527171765348,
    -0.004631962403223385,
    0.004302513781370401,
    -0.0037802032973215244,
    0.003123626633039348,
    -0.0023796131481597627,
    0.002123135620201503,
    -0.002209420125823635,
    0.0008516084850902916,
    0.00043750070002166136,
    0.0013403454082210149,
    -0.0018882304066593835,
)
# moment, split law of degree 20: P(z), z = y - 1/2; entries c_0, ..., c_20
SPLIT_MOMENT_20 = (
    0.21364994701951967,
    -0.02423336865364584,
    -0.011044703461310904,
    0.013080366926846304,
    -0.007796328546174567,
    0.002379093236693732,
    0.001431622673907788,
    -0.0035933563611543783,
    0.004514820555540511,
    -0.0046345446814320965,
    0.004298011769653136,
    -0.0037548254141235417,
    0.003165934663727128,
    -0.0025306411126460567,
    0.0018765957823047906,
    -0.0016741711093503284,
    0.0017192650064286087,
    -0.0006020712511558314,
    -0.0003468977404337348,
    -0.0010363644692559057,
    0.0013907682223474882,
)
# moment, split law of degree 21: P(z), z = y - 1/2; entries c_0, ..., c_21
SPLIT_MOMENT_21 = (
    0.2136499470195182,
    -0.02423336865366535,
    -0.01104470346017825,
    0.013080366932226459,
    -0.0077963286911522075,
    0.0023790927881005143,
    0.0014316298641897048,
    -0.0035933388512964693,
    0.004514639497103716,
    -0.004634926101437742,
    0.00430063167941387,
    -0.003749779595898077,
    0.0031428341449073467,
    -0.0025727446467665284,
    0.0020028168861420687,
    -0.0014515806715626647,
    0.0013018918922747932,
    -0.0013245512380514687,
    0.0004183529575023843,
    0.0002761273139433241,
    0.00079354547602664,
    -0.0010210645724340996,
)
# moment, split law of degree 22: P(z), z = y - 1/2; entries c_0, ..., c_22
SPLIT_MOMENT_22 = (
    0.21364994701951812,
    -0.024233368653655052,
    -0.01104470346009094,
    0.013080366929277464,
    -0.007796328704395033,
    0.0023790930364090417,
    0.0014316306621589814,
    -0.003593348428751953,
    0.004514614463918225,
    -0.004634723117989671,
    0.004301095167595868,
    -0.003752365997239995,
    0.003137438641070471,
    -0.002552077329341507,
    0.0020433911763264633,
    -0.0015559452198029048,
    0.001105144161620686,
    -0.0010011134300412835,
    0.001012071246294166,
    -0.0002854868368070745,
    -0.00022003339983245608,
    -0.0006026541524170297,
    0.0007474360742372501,
)
# moment, split law of degree 23: P(z), z = y - 1/2; entries c_0, ..., c_23
SPLIT_MOMENT_23 = (
    0.21364994701951814,
    -0.024233368653654212,
    -0.011044703460131087,
    0.01308036692900036,
    -0.007796328698098671,
    0.002379093063890115,
    0.0014316302776859252,
    -0.0035933497039568594,
    0.0045146264911425866,
    -0.004634689864299248,
    0.004300875801634938,
    -0.003752900675405305,
    0.0031399326212253748,
    -0.0025465169232413093,
    0.0020251783822386672,
    -0.0015940506133189226,
    0.001190620791641637,
    -0.0008302122107572322,
    0.0007628203015973045,
    -0.000768004251567022,
    0.00019100537341184198,
    0.00017516024166182184,
    0.0004544885075728565,
    -0.0005456639034878893,
)

LAWS = (
    ('force:split:6', 'split[y^6]', 'force', 6, SPLIT_FORCE_6, 0.00027305125395295004, 1.2360283000028573, 0.5, True),
    ('force:split:7', 'split[y^7]', 'force', 7, SPLIT_FORCE_7, 2.6940563596798e-05, 1.1197861061288923, 0.5, True),
    ('force:split:8', 'split[y^8]', 'force', 8, SPLIT_FORCE_8, 3.1371260914283004e-06, 1.0704917112652308, 0.5, True),
    ('force:split:9', 'split[y^9]', 'force', 9, SPLIT_FORCE_9, 4.0281222649579e-07, 1.1709067165303304, 0.5, True),
    ('force:split:10', 'split[y^10]', 'force', 10, SPLIT_FORCE_10, 5.5150071560682005e-08, 1.5869259907123308, 0.5, True),
    ('force:split:11', 'split[y^11]', 'force', 11, SPLIT_FORCE_11, 7.898137342442e-09, 1.3779875659000513, 0.5, True),
    ('force:split:12', 'split[y^12]', 'force', 12, SPLIT_FORCE_12, 1.1690154240718001e-09, 1.8940147549682327, 0.5, True),
    ('force:split:13', 'split[y^13]', 'force', 13, SPLIT_FORCE_13, 1.7740271877439e-10, 1.04261555233442, 0.5, True),
    ('force:split:14', 'split[y^14]', 'force', 14, SPLIT_FORCE_14, 2.7449059487383e-11, 1.1431725097718637, 0.5, True),
    ('force:split:15', 'split[y^15]', 'force', 15, SPLIT_FORCE_15, 4.3130005463519e-12, 1.0577454480391986, 0.5, True),
    ('force:split:16', 'split[y^16]', 'force', 16, SPLIT_FORCE_16, 6.861596146712701e-13, 2.5072132840163253, 0.5, True),
    ('force:split:17', 'split[y^17]', 'force', 17, SPLIT_FORCE_17, 1.1027708531852001e-13, 1.069320493956994, 0.5, True),
    ('force:split:18', 'split[y^18]', 'force', 18, SPLIT_FORCE_18, 1.7873230860438e-14, 1.349190660765253, 0.5, True),
    ('force:split:19', 'split[y^19]', 'force', 19, SPLIT_FORCE_19, 2.9173183661671e-15, 1.1896143812591273, 0.5, True),
    ('force:split:20', 'split[y^20]', 'force', 20, SPLIT_FORCE_20, 4.7901994117009e-16, 2.3667456749464226, 0.5, True),
    ('force:split:21', 'split[y^21]', 'force', 21, SPLIT_FORCE_21, 7.9055096988764e-17, 2.478612636200134, 0.5, True),
    ('force:split:22', 'split[y^22]', 'force', 22, SPLIT_FORCE_22, 1.3103900594412002e-17, 1.1086265232135746, 0.5, True),
    ('force:split:23', 'split[y^23]', 'force', 23, SPLIT_FORCE_23, 2.1802614876388e-18, 1.1866137534741203, 0.5, True),
    ('moment:split:6', 'split[y^6]', 'moment', 6, SPLIT_MOMENT_6, 0.0013818294321252002, 1.243971603980432, 0.5, True),
    ('moment:split:7', 'split[y^7]', 'moment', 7, SPLIT_MOMENT_7, 0.00015248974043969, 1.1232101424623182, 0.5, True),
    ('moment:split:8', 'split[y^8]', 'moment', 8, SPLIT_MOMENT_8, 1.9771517067113e-05, 1.0722072008913495, 0.5, True),
    ('moment:split:9', 'split[y^9]', 'moment', 9, SPLIT_MOMENT_9, 2.8081449095962003e-06, 4.448858197401297, 0.5, True),
    ('moment:split:10', 'split[y^10]', 'moment', 10, SPLIT_MOMENT_10, 4.2235529541426e-07, 1.5987273772528552, 0.5, True),
    ('moment:split:11', 'split[y^11]', 'moment', 11, SPLIT_MOMENT_11, 6.601316435093001e-08, 5.6021534565816316, 0.5, True),
    ('moment:split:12', 'split[y^12]', 'moment', 12, SPLIT_MOMENT_12, 1.0599897730095e-08, 1.9084287139811447, 0.5, True),
    ('moment:split:13', 'split[y^13]', 'moment', 13, SPLIT_MOMENT_13, 1.7357051278454e-09, 2.062763695542693, 0.5, True),
    ('moment:split:14', 'split[y^14]', 'moment', 14, SPLIT_MOMENT_14, 2.8838922276414004e-10, 1.145556812813973, 0.5, True),
    ('moment:split:15', 'split[y^15]', 'moment', 15, SPLIT_MOMENT_15, 4.8449329022737e-11, 1.1120669378014336, 0.5, True),
    ('moment:split:16', 'split[y^16]', 'moment', 16, SPLIT_MOMENT_16, 8.2092705915087e-12, 1.933248409744152, 0.5, True),
    ('moment:split:17', 'split[y^17]', 'moment', 17, SPLIT_MOMENT_17, 1.4002961977927e-12, 1.070283481677576, 0.5, True),
    ('moment:split:18', 'split[y^18]', 'moment', 18, SPLIT_MOMENT_18, 2.4011815619529005e-13, 1.3537128673432175, 0.5, True),
    ('moment:split:19', 'split[y^19]', 'moment', 19, SPLIT_MOMENT_19, 4.1347990788305e-14, 1.2829876912718845, 0.5, True),
    ('moment:split:20', 'split[y^20]', 'moment', 20, SPLIT_MOMENT_20, 7.144095187842201e-15, 2.3797715839400837, 0.5, True),
    ('moment:split:21', 'split[y^21]', 'moment', 21, SPLIT_MOMENT_21, 1.2377135538578001e-15, 3.291078925556887, 0.5, True),
    ('moment:split:22', 'split[y^22]', 'moment', 22, SPLIT_MOMENT_22, 2.1490590543733001e-16, 1.1098711047031642, 0.5, True),
    ('moment:split:23', 'split[y^23]', 'moment', 23, SPLIT_MOMENT_23, 3.7381074275982e-17, 1.1886568579599568, 0.5, True),
)

PAIRS = ((22, 23), (21, 23), (21, 22), (20, 22), (20, 21), (19, 21), (19, 20), (18, 20), (18, 19), (17, 19), (17, 18), (16, 18), (16, 17), (15, 17), (15, 16), (14, 16), (14, 15), (13, 15), (13, 14), (12, 14), (12, 13), (11, 13), (11, 12), (10, 12), (10, 11), (9, 11), (9, 10), (9, 9), (8, 9), (8, 8), (7, 8), (7, 7), (6, 7), (6, 6))


@jit
def force_split_6_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_6[0] + (w * (SPLIT_FORCE_6[2] + (w * (SPLIT_FORCE_6[4] + (w * SPLIT_FORCE_6[6])))))) + (z * (SPLIT_FORCE_6[1] + (w * (SPLIT_FORCE_6[3] + (w * SPLIT_FORCE_6[5])))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_6_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_6[0] + (w * (SPLIT_FORCE_6[2] + (w * (SPLIT_FORCE_6[4] + (w * SPLIT_FORCE_6[6])))))) + (z * (SPLIT_FORCE_6[1] + (w * (SPLIT_FORCE_6[3] + (w * SPLIT_FORCE_6[5])))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_7_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_7[0] + (w * (SPLIT_FORCE_7[2] + (w * (SPLIT_FORCE_7[4] + (w * SPLIT_FORCE_7[6])))))) + (z * (SPLIT_FORCE_7[1] + (w * (SPLIT_FORCE_7[3] + (w * (SPLIT_FORCE_7[5] + (w * SPLIT_FORCE_7[7])))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_7_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_7[0] + (w * (SPLIT_FORCE_7[2] + (w * (SPLIT_FORCE_7[4] + (w * SPLIT_FORCE_7[6])))))) + (z * (SPLIT_FORCE_7[1] + (w * (SPLIT_FORCE_7[3] + (w * (SPLIT_FORCE_7[5] + (w * SPLIT_FORCE_7[7])))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_8_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_8[0] + (w * (SPLIT_FORCE_8[2] + (w * (SPLIT_FORCE_8[4] + (w * (SPLIT_FORCE_8[6] + (w * SPLIT_FORCE_8[8])))))))) + (z * (SPLIT_FORCE_8[1] + (w * (SPLIT_FORCE_8[3] + (w * (SPLIT_FORCE_8[5] + (w * SPLIT_FORCE_8[7])))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_8_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_8[0] + (w * (SPLIT_FORCE_8[2] + (w * (SPLIT_FORCE_8[4] + (w * (SPLIT_FORCE_8[6] + (w * SPLIT_FORCE_8[8])))))))) + (z * (SPLIT_FORCE_8[1] + (w * (SPLIT_FORCE_8[3] + (w * (SPLIT_FORCE_8[5] + (w * SPLIT_FORCE_8[7])))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_9_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_9[0] + (w * (SPLIT_FORCE_9[2] + (w * (SPLIT_FORCE_9[4] + (w * (SPLIT_FORCE_9[6] + (w * SPLIT_FORCE_9[8])))))))) + (z * (SPLIT_FORCE_9[1] + (w * (SPLIT_FORCE_9[3] + (w * (SPLIT_FORCE_9[5] + (w * (SPLIT_FORCE_9[7] + (w * SPLIT_FORCE_9[9])))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_9_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_9[0] + (w * (SPLIT_FORCE_9[2] + (w * (SPLIT_FORCE_9[4] + (w * (SPLIT_FORCE_9[6] + (w * SPLIT_FORCE_9[8])))))))) + (z * (SPLIT_FORCE_9[1] + (w * (SPLIT_FORCE_9[3] + (w * (SPLIT_FORCE_9[5] + (w * (SPLIT_FORCE_9[7] + (w * SPLIT_FORCE_9[9])))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_10_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_10[0] + (w * (SPLIT_FORCE_10[2] + (w * (SPLIT_FORCE_10[4] + (w * (SPLIT_FORCE_10[6] + (w * (SPLIT_FORCE_10[8] + (w * SPLIT_FORCE_10[10])))))))))) + (z * (SPLIT_FORCE_10[1] + (w * (SPLIT_FORCE_10[3] + (w * (SPLIT_FORCE_10[5] + (w * (SPLIT_FORCE_10[7] + (w * SPLIT_FORCE_10[9])))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_10_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_10[0] + (w * (SPLIT_FORCE_10[2] + (w * (SPLIT_FORCE_10[4] + (w * (SPLIT_FORCE_10[6] + (w * (SPLIT_FORCE_10[8] + (w * SPLIT_FORCE_10[10])))))))))) + (z * (SPLIT_FORCE_10[1] + (w * (SPLIT_FORCE_10[3] + (w * (SPLIT_FORCE_10[5] + (w * (SPLIT_FORCE_10[7] + (w * SPLIT_FORCE_10[9])))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_11_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_11[0] + (w * (SPLIT_FORCE_11[2] + (w * (SPLIT_FORCE_11[4] + (w * (SPLIT_FORCE_11[6] + (w * (SPLIT_FORCE_11[8] + (w * SPLIT_FORCE_11[10])))))))))) + (z * (SPLIT_FORCE_11[1] + (w * (SPLIT_FORCE_11[3] + (w * (SPLIT_FORCE_11[5] + (w * (SPLIT_FORCE_11[7] + (w * (SPLIT_FORCE_11[9] + (w * SPLIT_FORCE_11[11])))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_11_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_11[0] + (w * (SPLIT_FORCE_11[2] + (w * (SPLIT_FORCE_11[4] + (w * (SPLIT_FORCE_11[6] + (w * (SPLIT_FORCE_11[8] + (w * SPLIT_FORCE_11[10])))))))))) + (z * (SPLIT_FORCE_11[1] + (w * (SPLIT_FORCE_11[3] + (w * (SPLIT_FORCE_11[5] + (w * (SPLIT_FORCE_11[7] + (w * (SPLIT_FORCE_11[9] + (w * SPLIT_FORCE_11[11])))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_12_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_12[0] + (w * (SPLIT_FORCE_12[2] + (w * (SPLIT_FORCE_12[4] + (w * (SPLIT_FORCE_12[6] + (w * (SPLIT_FORCE_12[8] + (w * (SPLIT_FORCE_12[10] + (w * SPLIT_FORCE_12[12])))))))))))) + (z * (SPLIT_FORCE_12[1] + (w * (SPLIT_FORCE_12[3] + (w * (SPLIT_FORCE_12[5] + (w * (SPLIT_FORCE_12[7] + (w * (SPLIT_FORCE_12[9] + (w * SPLIT_FORCE_12[11])))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_12_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_12[0] + (w * (SPLIT_FORCE_12[2] + (w * (SPLIT_FORCE_12[4] + (w * (SPLIT_FORCE_12[6] + (w * (SPLIT_FORCE_12[8] + (w * (SPLIT_FORCE_12[10] + (w * SPLIT_FORCE_12[12])))))))))))) + (z * (SPLIT_FORCE_12[1] + (w * (SPLIT_FORCE_12[3] + (w * (SPLIT_FORCE_12[5] + (w * (SPLIT_FORCE_12[7] + (w * (SPLIT_FORCE_12[9] + (w * SPLIT_FORCE_12[11])))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_13_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_13[0] + (w * (SPLIT_FORCE_13[2] + (w * (SPLIT_FORCE_13[4] + (w * (SPLIT_FORCE_13[6] + (w * (SPLIT_FORCE_13[8] + (w * (SPLIT_FORCE_13[10] + (w * SPLIT_FORCE_13[12])))))))))))) + (z * (SPLIT_FORCE_13[1] + (w * (SPLIT_FORCE_13[3] + (w * (SPLIT_FORCE_13[5] + (w * (SPLIT_FORCE_13[7] + (w * (SPLIT_FORCE_13[9] + (w * (SPLIT_FORCE_13[11] + (w * SPLIT_FORCE_13[13])))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_13_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_13[0] + (w * (SPLIT_FORCE_13[2] + (w * (SPLIT_FORCE_13[4] + (w * (SPLIT_FORCE_13[6] + (w * (SPLIT_FORCE_13[8] + (w * (SPLIT_FORCE_13[10] + (w * SPLIT_FORCE_13[12])))))))))))) + (z * (SPLIT_FORCE_13[1] + (w * (SPLIT_FORCE_13[3] + (w * (SPLIT_FORCE_13[5] + (w * (SPLIT_FORCE_13[7] + (w * (SPLIT_FORCE_13[9] + (w * (SPLIT_FORCE_13[11] + (w * SPLIT_FORCE_13[13])))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_14_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_14[0] + (w * (SPLIT_FORCE_14[2] + (w * (SPLIT_FORCE_14[4] + (w * (SPLIT_FORCE_14[6] + (w * (SPLIT_FORCE_14[8] + (w * (SPLIT_FORCE_14[10] + (w * (SPLIT_FORCE_14[12] + (w * SPLIT_FORCE_14[14])))))))))))))) + (z * (SPLIT_FORCE_14[1] + (w * (SPLIT_FORCE_14[3] + (w * (SPLIT_FORCE_14[5] + (w * (SPLIT_FORCE_14[7] + (w * (SPLIT_FORCE_14[9] + (w * (SPLIT_FORCE_14[11] + (w * SPLIT_FORCE_14[13])))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_14_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_14[0] + (w * (SPLIT_FORCE_14[2] + (w * (SPLIT_FORCE_14[4] + (w * (SPLIT_FORCE_14[6] + (w * (SPLIT_FORCE_14[8] + (w * (SPLIT_FORCE_14[10] + (w * (SPLIT_FORCE_14[12] + (w * SPLIT_FORCE_14[14])))))))))))))) + (z * (SPLIT_FORCE_14[1] + (w * (SPLIT_FORCE_14[3] + (w * (SPLIT_FORCE_14[5] + (w * (SPLIT_FORCE_14[7] + (w * (SPLIT_FORCE_14[9] + (w * (SPLIT_FORCE_14[11] + (w * SPLIT_FORCE_14[13])))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_15_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_15[0] + (w * (SPLIT_FORCE_15[2] + (w * (SPLIT_FORCE_15[4] + (w * (SPLIT_FORCE_15[6] + (w * (SPLIT_FORCE_15[8] + (w * (SPLIT_FORCE_15[10] + (w * (SPLIT_FORCE_15[12] + (w * SPLIT_FORCE_15[14])))))))))))))) + (z * (SPLIT_FORCE_15[1] + (w * (SPLIT_FORCE_15[3] + (w * (SPLIT_FORCE_15[5] + (w * (SPLIT_FORCE_15[7] + (w * (SPLIT_FORCE_15[9] + (w * (SPLIT_FORCE_15[11] + (w * (SPLIT_FORCE_15[13] + (w * SPLIT_FORCE_15[15])))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_15_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_15[0] + (w * (SPLIT_FORCE_15[2] + (w * (SPLIT_FORCE_15[4] + (w * (SPLIT_FORCE_15[6] + (w * (SPLIT_FORCE_15[8] + (w * (SPLIT_FORCE_15[10] + (w * (SPLIT_FORCE_15[12] + (w * SPLIT_FORCE_15[14])))))))))))))) + (z * (SPLIT_FORCE_15[1] + (w * (SPLIT_FORCE_15[3] + (w * (SPLIT_FORCE_15[5] + (w * (SPLIT_FORCE_15[7] + (w * (SPLIT_FORCE_15[9] + (w * (SPLIT_FORCE_15[11] + (w * (SPLIT_FORCE_15[13] + (w * SPLIT_FORCE_15[15])))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_16_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_16[0] + (w * (SPLIT_FORCE_16[2] + (w * (SPLIT_FORCE_16[4] + (w * (SPLIT_FORCE_16[6] + (w * (SPLIT_FORCE_16[8] + (w * (SPLIT_FORCE_16[10] + (w * (SPLIT_FORCE_16[12] + (w * (SPLIT_FORCE_16[14] + (w * SPLIT_FORCE_16[16])))))))))))))))) + (z * (SPLIT_FORCE_16[1] + (w * (SPLIT_FORCE_16[3] + (w * (SPLIT_FORCE_16[5] + (w * (SPLIT_FORCE_16[7] + (w * (SPLIT_FORCE_16[9] + (w * (SPLIT_FORCE_16[11] + (w * (SPLIT_FORCE_16[13] + (w * SPLIT_FORCE_16[15])))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_16_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_16[0] + (w * (SPLIT_FORCE_16[2] + (w * (SPLIT_FORCE_16[4] + (w * (SPLIT_FORCE_16[6] + (w * (SPLIT_FORCE_16[8] + (w * (SPLIT_FORCE_16[10] + (w * (SPLIT_FORCE_16[12] + (w * (SPLIT_FORCE_16[14] + (w * SPLIT_FORCE_16[16])))))))))))))))) + (z * (SPLIT_FORCE_16[1] + (w * (SPLIT_FORCE_16[3] + (w * (SPLIT_FORCE_16[5] + (w * (SPLIT_FORCE_16[7] + (w * (SPLIT_FORCE_16[9] + (w * (SPLIT_FORCE_16[11] + (w * (SPLIT_FORCE_16[13] + (w * SPLIT_FORCE_16[15])))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_17_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_17[0] + (w * (SPLIT_FORCE_17[2] + (w * (SPLIT_FORCE_17[4] + (w * (SPLIT_FORCE_17[6] + (w * (SPLIT_FORCE_17[8] + (w * (SPLIT_FORCE_17[10] + (w * (SPLIT_FORCE_17[12] + (w * (SPLIT_FORCE_17[14] + (w * SPLIT_FORCE_17[16])))))))))))))))) + (z * (SPLIT_FORCE_17[1] + (w * (SPLIT_FORCE_17[3] + (w * (SPLIT_FORCE_17[5] + (w * (SPLIT_FORCE_17[7] + (w * (SPLIT_FORCE_17[9] + (w * (SPLIT_FORCE_17[11] + (w * (SPLIT_FORCE_17[13] + (w * (SPLIT_FORCE_17[15] + (w * SPLIT_FORCE_17[17])))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_17_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_17[0] + (w * (SPLIT_FORCE_17[2] + (w * (SPLIT_FORCE_17[4] + (w * (SPLIT_FORCE_17[6] + (w * (SPLIT_FORCE_17[8] + (w * (SPLIT_FORCE_17[10] + (w * (SPLIT_FORCE_17[12] + (w * (SPLIT_FORCE_17[14] + (w * SPLIT_FORCE_17[16])))))))))))))))) + (z * (SPLIT_FORCE_17[1] + (w * (SPLIT_FORCE_17[3] + (w * (SPLIT_FORCE_17[5] + (w * (SPLIT_FORCE_17[7] + (w * (SPLIT_FORCE_17[9] + (w * (SPLIT_FORCE_17[11] + (w * (SPLIT_FORCE_17[13] + (w * (SPLIT_FORCE_17[15] + (w * SPLIT_FORCE_17[17])))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_18_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_18[0] + (w * (SPLIT_FORCE_18[2] + (w * (SPLIT_FORCE_18[4] + (w * (SPLIT_FORCE_18[6] + (w * (SPLIT_FORCE_18[8] + (w * (SPLIT_FORCE_18[10] + (w * (SPLIT_FORCE_18[12] + (w * (SPLIT_FORCE_18[14] + (w * (SPLIT_FORCE_18[16] + (w * SPLIT_FORCE_18[18])))))))))))))))))) + (z * (SPLIT_FORCE_18[1] + (w * (SPLIT_FORCE_18[3] + (w * (SPLIT_FORCE_18[5] + (w * (SPLIT_FORCE_18[7] + (w * (SPLIT_FORCE_18[9] + (w * (SPLIT_FORCE_18[11] + (w * (SPLIT_FORCE_18[13] + (w * (SPLIT_FORCE_18[15] + (w * SPLIT_FORCE_18[17])))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_18_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_18[0] + (w * (SPLIT_FORCE_18[2] + (w * (SPLIT_FORCE_18[4] + (w * (SPLIT_FORCE_18[6] + (w * (SPLIT_FORCE_18[8] + (w * (SPLIT_FORCE_18[10] + (w * (SPLIT_FORCE_18[12] + (w * (SPLIT_FORCE_18[14] + (w * (SPLIT_FORCE_18[16] + (w * SPLIT_FORCE_18[18])))))))))))))))))) + (z * (SPLIT_FORCE_18[1] + (w * (SPLIT_FORCE_18[3] + (w * (SPLIT_FORCE_18[5] + (w * (SPLIT_FORCE_18[7] + (w * (SPLIT_FORCE_18[9] + (w * (SPLIT_FORCE_18[11] + (w * (SPLIT_FORCE_18[13] + (w * (SPLIT_FORCE_18[15] + (w * SPLIT_FORCE_18[17])))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_19_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_19[0] + (w * (SPLIT_FORCE_19[2] + (w * (SPLIT_FORCE_19[4] + (w * (SPLIT_FORCE_19[6] + (w * (SPLIT_FORCE_19[8] + (w * (SPLIT_FORCE_19[10] + (w * (SPLIT_FORCE_19[12] + (w * (SPLIT_FORCE_19[14] + (w * (SPLIT_FORCE_19[16] + (w * SPLIT_FORCE_19[18])))))))))))))))))) + (z * (SPLIT_FORCE_19[1] + (w * (SPLIT_FORCE_19[3] + (w * (SPLIT_FORCE_19[5] + (w * (SPLIT_FORCE_19[7] + (w * (SPLIT_FORCE_19[9] + (w * (SPLIT_FORCE_19[11] + (w * (SPLIT_FORCE_19[13] + (w * (SPLIT_FORCE_19[15] + (w * (SPLIT_FORCE_19[17] + (w * SPLIT_FORCE_19[19])))))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_19_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_19[0] + (w * (SPLIT_FORCE_19[2] + (w * (SPLIT_FORCE_19[4] + (w * (SPLIT_FORCE_19[6] + (w * (SPLIT_FORCE_19[8] + (w * (SPLIT_FORCE_19[10] + (w * (SPLIT_FORCE_19[12] + (w * (SPLIT_FORCE_19[14] + (w * (SPLIT_FORCE_19[16] + (w * SPLIT_FORCE_19[18])))))))))))))))))) + (z * (SPLIT_FORCE_19[1] + (w * (SPLIT_FORCE_19[3] + (w * (SPLIT_FORCE_19[5] + (w * (SPLIT_FORCE_19[7] + (w * (SPLIT_FORCE_19[9] + (w * (SPLIT_FORCE_19[11] + (w * (SPLIT_FORCE_19[13] + (w * (SPLIT_FORCE_19[15] + (w * (SPLIT_FORCE_19[17] + (w * SPLIT_FORCE_19[19])))))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_20_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_20[0] + (w * (SPLIT_FORCE_20[2] + (w * (SPLIT_FORCE_20[4] + (w * (SPLIT_FORCE_20[6] + (w * (SPLIT_FORCE_20[8] + (w * (SPLIT_FORCE_20[10] + (w * (SPLIT_FORCE_20[12] + (w * (SPLIT_FORCE_20[14] + (w * (SPLIT_FORCE_20[16] + (w * (SPLIT_FORCE_20[18] + (w * SPLIT_FORCE_20[20])))))))))))))))))))) + (z * (SPLIT_FORCE_20[1] + (w * (SPLIT_FORCE_20[3] + (w * (SPLIT_FORCE_20[5] + (w * (SPLIT_FORCE_20[7] + (w * (SPLIT_FORCE_20[9] + (w * (SPLIT_FORCE_20[11] + (w * (SPLIT_FORCE_20[13] + (w * (SPLIT_FORCE_20[15] + (w * (SPLIT_FORCE_20[17] + (w * SPLIT_FORCE_20[19])))))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_20_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_20[0] + (w * (SPLIT_FORCE_20[2] + (w * (SPLIT_FORCE_20[4] + (w * (SPLIT_FORCE_20[6] + (w * (SPLIT_FORCE_20[8] + (w * (SPLIT_FORCE_20[10] + (w * (SPLIT_FORCE_20[12] + (w * (SPLIT_FORCE_20[14] + (w * (SPLIT_FORCE_20[16] + (w * (SPLIT_FORCE_20[18] + (w * SPLIT_FORCE_20[20])))))))))))))))))))) + (z * (SPLIT_FORCE_20[1] + (w * (SPLIT_FORCE_20[3] + (w * (SPLIT_FORCE_20[5] + (w * (SPLIT_FORCE_20[7] + (w * (SPLIT_FORCE_20[9] + (w * (SPLIT_FORCE_20[11] + (w * (SPLIT_FORCE_20[13] + (w * (SPLIT_FORCE_20[15] + (w * (SPLIT_FORCE_20[17] + (w * SPLIT_FORCE_20[19])))))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_21_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_21[0] + (w * (SPLIT_FORCE_21[2] + (w * (SPLIT_FORCE_21[4] + (w * (SPLIT_FORCE_21[6] + (w * (SPLIT_FORCE_21[8] + (w * (SPLIT_FORCE_21[10] + (w * (SPLIT_FORCE_21[12] + (w * (SPLIT_FORCE_21[14] + (w * (SPLIT_FORCE_21[16] + (w * (SPLIT_FORCE_21[18] + (w * SPLIT_FORCE_21[20])))))))))))))))))))) + (z * (SPLIT_FORCE_21[1] + (w * (SPLIT_FORCE_21[3] + (w * (SPLIT_FORCE_21[5] + (w * (SPLIT_FORCE_21[7] + (w * (SPLIT_FORCE_21[9] + (w * (SPLIT_FORCE_21[11] + (w * (SPLIT_FORCE_21[13] + (w * (SPLIT_FORCE_21[15] + (w * (SPLIT_FORCE_21[17] + (w * (SPLIT_FORCE_21[19] + (w * SPLIT_FORCE_21[21])))))))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_21_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_21[0] + (w * (SPLIT_FORCE_21[2] + (w * (SPLIT_FORCE_21[4] + (w * (SPLIT_FORCE_21[6] + (w * (SPLIT_FORCE_21[8] + (w * (SPLIT_FORCE_21[10] + (w * (SPLIT_FORCE_21[12] + (w * (SPLIT_FORCE_21[14] + (w * (SPLIT_FORCE_21[16] + (w * (SPLIT_FORCE_21[18] + (w * SPLIT_FORCE_21[20])))))))))))))))))))) + (z * (SPLIT_FORCE_21[1] + (w * (SPLIT_FORCE_21[3] + (w * (SPLIT_FORCE_21[5] + (w * (SPLIT_FORCE_21[7] + (w * (SPLIT_FORCE_21[9] + (w * (SPLIT_FORCE_21[11] + (w * (SPLIT_FORCE_21[13] + (w * (SPLIT_FORCE_21[15] + (w * (SPLIT_FORCE_21[17] + (w * (SPLIT_FORCE_21[19] + (w * SPLIT_FORCE_21[21])))))))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_22_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_22[0] + (w * (SPLIT_FORCE_22[2] + (w * (SPLIT_FORCE_22[4] + (w * (SPLIT_FORCE_22[6] + (w * (SPLIT_FORCE_22[8] + (w * (SPLIT_FORCE_22[10] + (w * (SPLIT_FORCE_22[12] + (w * (SPLIT_FORCE_22[14] + (w * (SPLIT_FORCE_22[16] + (w * (SPLIT_FORCE_22[18] + (w * (SPLIT_FORCE_22[20] + (w * SPLIT_FORCE_22[22])))))))))))))))))))))) + (z * (SPLIT_FORCE_22[1] + (w * (SPLIT_FORCE_22[3] + (w * (SPLIT_FORCE_22[5] + (w * (SPLIT_FORCE_22[7] + (w * (SPLIT_FORCE_22[9] + (w * (SPLIT_FORCE_22[11] + (w * (SPLIT_FORCE_22[13] + (w * (SPLIT_FORCE_22[15] + (w * (SPLIT_FORCE_22[17] + (w * (SPLIT_FORCE_22[19] + (w * SPLIT_FORCE_22[21])))))))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_22_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_22[0] + (w * (SPLIT_FORCE_22[2] + (w * (SPLIT_FORCE_22[4] + (w * (SPLIT_FORCE_22[6] + (w * (SPLIT_FORCE_22[8] + (w * (SPLIT_FORCE_22[10] + (w * (SPLIT_FORCE_22[12] + (w * (SPLIT_FORCE_22[14] + (w * (SPLIT_FORCE_22[16] + (w * (SPLIT_FORCE_22[18] + (w * (SPLIT_FORCE_22[20] + (w * SPLIT_FORCE_22[22])))))))))))))))))))))) + (z * (SPLIT_FORCE_22[1] + (w * (SPLIT_FORCE_22[3] + (w * (SPLIT_FORCE_22[5] + (w * (SPLIT_FORCE_22[7] + (w * (SPLIT_FORCE_22[9] + (w * (SPLIT_FORCE_22[11] + (w * (SPLIT_FORCE_22[13] + (w * (SPLIT_FORCE_22[15] + (w * (SPLIT_FORCE_22[17] + (w * (SPLIT_FORCE_22[19] + (w * SPLIT_FORCE_22[21])))))))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def force_split_23_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        pf = (SPLIT_FORCE_23[0] + (w * (SPLIT_FORCE_23[2] + (w * (SPLIT_FORCE_23[4] + (w * (SPLIT_FORCE_23[6] + (w * (SPLIT_FORCE_23[8] + (w * (SPLIT_FORCE_23[10] + (w * (SPLIT_FORCE_23[12] + (w * (SPLIT_FORCE_23[14] + (w * (SPLIT_FORCE_23[16] + (w * (SPLIT_FORCE_23[18] + (w * (SPLIT_FORCE_23[20] + (w * SPLIT_FORCE_23[22])))))))))))))))))))))) + (z * (SPLIT_FORCE_23[1] + (w * (SPLIT_FORCE_23[3] + (w * (SPLIT_FORCE_23[5] + (w * (SPLIT_FORCE_23[7] + (w * (SPLIT_FORCE_23[9] + (w * (SPLIT_FORCE_23[11] + (w * (SPLIT_FORCE_23[13] + (w * (SPLIT_FORCE_23[15] + (w * (SPLIT_FORCE_23[17] + (w * (SPLIT_FORCE_23[19] + (w * (SPLIT_FORCE_23[21] + (w * SPLIT_FORCE_23[23])))))))))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        out[i] = of
    return bad


def force_split_23_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    pf = (SPLIT_FORCE_23[0] + (w * (SPLIT_FORCE_23[2] + (w * (SPLIT_FORCE_23[4] + (w * (SPLIT_FORCE_23[6] + (w * (SPLIT_FORCE_23[8] + (w * (SPLIT_FORCE_23[10] + (w * (SPLIT_FORCE_23[12] + (w * (SPLIT_FORCE_23[14] + (w * (SPLIT_FORCE_23[16] + (w * (SPLIT_FORCE_23[18] + (w * (SPLIT_FORCE_23[20] + (w * SPLIT_FORCE_23[22])))))))))))))))))))))) + (z * (SPLIT_FORCE_23[1] + (w * (SPLIT_FORCE_23[3] + (w * (SPLIT_FORCE_23[5] + (w * (SPLIT_FORCE_23[7] + (w * (SPLIT_FORCE_23[9] + (w * (SPLIT_FORCE_23[11] + (w * (SPLIT_FORCE_23[13] + (w * (SPLIT_FORCE_23[15] + (w * (SPLIT_FORCE_23[17] + (w * (SPLIT_FORCE_23[19] + (w * (SPLIT_FORCE_23[21] + (w * SPLIT_FORCE_23[23])))))))))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    return of


@jit
def moment_split_6_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_6[0] + (w * (SPLIT_MOMENT_6[2] + (w * (SPLIT_MOMENT_6[4] + (w * SPLIT_MOMENT_6[6])))))) + (z * (SPLIT_MOMENT_6[1] + (w * (SPLIT_MOMENT_6[3] + (w * SPLIT_MOMENT_6[5])))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_6_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_6[0] + (w * (SPLIT_MOMENT_6[2] + (w * (SPLIT_MOMENT_6[4] + (w * SPLIT_MOMENT_6[6])))))) + (z * (SPLIT_MOMENT_6[1] + (w * (SPLIT_MOMENT_6[3] + (w * SPLIT_MOMENT_6[5])))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_7_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_7[0] + (w * (SPLIT_MOMENT_7[2] + (w * (SPLIT_MOMENT_7[4] + (w * SPLIT_MOMENT_7[6])))))) + (z * (SPLIT_MOMENT_7[1] + (w * (SPLIT_MOMENT_7[3] + (w * (SPLIT_MOMENT_7[5] + (w * SPLIT_MOMENT_7[7])))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_7_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_7[0] + (w * (SPLIT_MOMENT_7[2] + (w * (SPLIT_MOMENT_7[4] + (w * SPLIT_MOMENT_7[6])))))) + (z * (SPLIT_MOMENT_7[1] + (w * (SPLIT_MOMENT_7[3] + (w * (SPLIT_MOMENT_7[5] + (w * SPLIT_MOMENT_7[7])))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_8_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_8[0] + (w * (SPLIT_MOMENT_8[2] + (w * (SPLIT_MOMENT_8[4] + (w * (SPLIT_MOMENT_8[6] + (w * SPLIT_MOMENT_8[8])))))))) + (z * (SPLIT_MOMENT_8[1] + (w * (SPLIT_MOMENT_8[3] + (w * (SPLIT_MOMENT_8[5] + (w * SPLIT_MOMENT_8[7])))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_8_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_8[0] + (w * (SPLIT_MOMENT_8[2] + (w * (SPLIT_MOMENT_8[4] + (w * (SPLIT_MOMENT_8[6] + (w * SPLIT_MOMENT_8[8])))))))) + (z * (SPLIT_MOMENT_8[1] + (w * (SPLIT_MOMENT_8[3] + (w * (SPLIT_MOMENT_8[5] + (w * SPLIT_MOMENT_8[7])))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_9_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_9[0] + (w * (SPLIT_MOMENT_9[2] + (w * (SPLIT_MOMENT_9[4] + (w * (SPLIT_MOMENT_9[6] + (w * SPLIT_MOMENT_9[8])))))))) + (z * (SPLIT_MOMENT_9[1] + (w * (SPLIT_MOMENT_9[3] + (w * (SPLIT_MOMENT_9[5] + (w * (SPLIT_MOMENT_9[7] + (w * SPLIT_MOMENT_9[9])))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_9_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_9[0] + (w * (SPLIT_MOMENT_9[2] + (w * (SPLIT_MOMENT_9[4] + (w * (SPLIT_MOMENT_9[6] + (w * SPLIT_MOMENT_9[8])))))))) + (z * (SPLIT_MOMENT_9[1] + (w * (SPLIT_MOMENT_9[3] + (w * (SPLIT_MOMENT_9[5] + (w * (SPLIT_MOMENT_9[7] + (w * SPLIT_MOMENT_9[9])))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_10_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_10[0] + (w * (SPLIT_MOMENT_10[2] + (w * (SPLIT_MOMENT_10[4] + (w * (SPLIT_MOMENT_10[6] + (w * (SPLIT_MOMENT_10[8] + (w * SPLIT_MOMENT_10[10])))))))))) + (z * (SPLIT_MOMENT_10[1] + (w * (SPLIT_MOMENT_10[3] + (w * (SPLIT_MOMENT_10[5] + (w * (SPLIT_MOMENT_10[7] + (w * SPLIT_MOMENT_10[9])))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_10_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_10[0] + (w * (SPLIT_MOMENT_10[2] + (w * (SPLIT_MOMENT_10[4] + (w * (SPLIT_MOMENT_10[6] + (w * (SPLIT_MOMENT_10[8] + (w * SPLIT_MOMENT_10[10])))))))))) + (z * (SPLIT_MOMENT_10[1] + (w * (SPLIT_MOMENT_10[3] + (w * (SPLIT_MOMENT_10[5] + (w * (SPLIT_MOMENT_10[7] + (w * SPLIT_MOMENT_10[9])))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_11_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_11[0] + (w * (SPLIT_MOMENT_11[2] + (w * (SPLIT_MOMENT_11[4] + (w * (SPLIT_MOMENT_11[6] + (w * (SPLIT_MOMENT_11[8] + (w * SPLIT_MOMENT_11[10])))))))))) + (z * (SPLIT_MOMENT_11[1] + (w * (SPLIT_MOMENT_11[3] + (w * (SPLIT_MOMENT_11[5] + (w * (SPLIT_MOMENT_11[7] + (w * (SPLIT_MOMENT_11[9] + (w * SPLIT_MOMENT_11[11])))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_11_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_11[0] + (w * (SPLIT_MOMENT_11[2] + (w * (SPLIT_MOMENT_11[4] + (w * (SPLIT_MOMENT_11[6] + (w * (SPLIT_MOMENT_11[8] + (w * SPLIT_MOMENT_11[10])))))))))) + (z * (SPLIT_MOMENT_11[1] + (w * (SPLIT_MOMENT_11[3] + (w * (SPLIT_MOMENT_11[5] + (w * (SPLIT_MOMENT_11[7] + (w * (SPLIT_MOMENT_11[9] + (w * SPLIT_MOMENT_11[11])))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_12_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_12[0] + (w * (SPLIT_MOMENT_12[2] + (w * (SPLIT_MOMENT_12[4] + (w * (SPLIT_MOMENT_12[6] + (w * (SPLIT_MOMENT_12[8] + (w * (SPLIT_MOMENT_12[10] + (w * SPLIT_MOMENT_12[12])))))))))))) + (z * (SPLIT_MOMENT_12[1] + (w * (SPLIT_MOMENT_12[3] + (w * (SPLIT_MOMENT_12[5] + (w * (SPLIT_MOMENT_12[7] + (w * (SPLIT_MOMENT_12[9] + (w * SPLIT_MOMENT_12[11])))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_12_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_12[0] + (w * (SPLIT_MOMENT_12[2] + (w * (SPLIT_MOMENT_12[4] + (w * (SPLIT_MOMENT_12[6] + (w * (SPLIT_MOMENT_12[8] + (w * (SPLIT_MOMENT_12[10] + (w * SPLIT_MOMENT_12[12])))))))))))) + (z * (SPLIT_MOMENT_12[1] + (w * (SPLIT_MOMENT_12[3] + (w * (SPLIT_MOMENT_12[5] + (w * (SPLIT_MOMENT_12[7] + (w * (SPLIT_MOMENT_12[9] + (w * SPLIT_MOMENT_12[11])))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_13_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_13[0] + (w * (SPLIT_MOMENT_13[2] + (w * (SPLIT_MOMENT_13[4] + (w * (SPLIT_MOMENT_13[6] + (w * (SPLIT_MOMENT_13[8] + (w * (SPLIT_MOMENT_13[10] + (w * SPLIT_MOMENT_13[12])))))))))))) + (z * (SPLIT_MOMENT_13[1] + (w * (SPLIT_MOMENT_13[3] + (w * (SPLIT_MOMENT_13[5] + (w * (SPLIT_MOMENT_13[7] + (w * (SPLIT_MOMENT_13[9] + (w * (SPLIT_MOMENT_13[11] + (w * SPLIT_MOMENT_13[13])))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_13_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_13[0] + (w * (SPLIT_MOMENT_13[2] + (w * (SPLIT_MOMENT_13[4] + (w * (SPLIT_MOMENT_13[6] + (w * (SPLIT_MOMENT_13[8] + (w * (SPLIT_MOMENT_13[10] + (w * SPLIT_MOMENT_13[12])))))))))))) + (z * (SPLIT_MOMENT_13[1] + (w * (SPLIT_MOMENT_13[3] + (w * (SPLIT_MOMENT_13[5] + (w * (SPLIT_MOMENT_13[7] + (w * (SPLIT_MOMENT_13[9] + (w * (SPLIT_MOMENT_13[11] + (w * SPLIT_MOMENT_13[13])))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_14_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_14[0] + (w * (SPLIT_MOMENT_14[2] + (w * (SPLIT_MOMENT_14[4] + (w * (SPLIT_MOMENT_14[6] + (w * (SPLIT_MOMENT_14[8] + (w * (SPLIT_MOMENT_14[10] + (w * (SPLIT_MOMENT_14[12] + (w * SPLIT_MOMENT_14[14])))))))))))))) + (z * (SPLIT_MOMENT_14[1] + (w * (SPLIT_MOMENT_14[3] + (w * (SPLIT_MOMENT_14[5] + (w * (SPLIT_MOMENT_14[7] + (w * (SPLIT_MOMENT_14[9] + (w * (SPLIT_MOMENT_14[11] + (w * SPLIT_MOMENT_14[13])))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_14_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_14[0] + (w * (SPLIT_MOMENT_14[2] + (w * (SPLIT_MOMENT_14[4] + (w * (SPLIT_MOMENT_14[6] + (w * (SPLIT_MOMENT_14[8] + (w * (SPLIT_MOMENT_14[10] + (w * (SPLIT_MOMENT_14[12] + (w * SPLIT_MOMENT_14[14])))))))))))))) + (z * (SPLIT_MOMENT_14[1] + (w * (SPLIT_MOMENT_14[3] + (w * (SPLIT_MOMENT_14[5] + (w * (SPLIT_MOMENT_14[7] + (w * (SPLIT_MOMENT_14[9] + (w * (SPLIT_MOMENT_14[11] + (w * SPLIT_MOMENT_14[13])))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_15_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_15[0] + (w * (SPLIT_MOMENT_15[2] + (w * (SPLIT_MOMENT_15[4] + (w * (SPLIT_MOMENT_15[6] + (w * (SPLIT_MOMENT_15[8] + (w * (SPLIT_MOMENT_15[10] + (w * (SPLIT_MOMENT_15[12] + (w * SPLIT_MOMENT_15[14])))))))))))))) + (z * (SPLIT_MOMENT_15[1] + (w * (SPLIT_MOMENT_15[3] + (w * (SPLIT_MOMENT_15[5] + (w * (SPLIT_MOMENT_15[7] + (w * (SPLIT_MOMENT_15[9] + (w * (SPLIT_MOMENT_15[11] + (w * (SPLIT_MOMENT_15[13] + (w * SPLIT_MOMENT_15[15])))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_15_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_15[0] + (w * (SPLIT_MOMENT_15[2] + (w * (SPLIT_MOMENT_15[4] + (w * (SPLIT_MOMENT_15[6] + (w * (SPLIT_MOMENT_15[8] + (w * (SPLIT_MOMENT_15[10] + (w * (SPLIT_MOMENT_15[12] + (w * SPLIT_MOMENT_15[14])))))))))))))) + (z * (SPLIT_MOMENT_15[1] + (w * (SPLIT_MOMENT_15[3] + (w * (SPLIT_MOMENT_15[5] + (w * (SPLIT_MOMENT_15[7] + (w * (SPLIT_MOMENT_15[9] + (w * (SPLIT_MOMENT_15[11] + (w * (SPLIT_MOMENT_15[13] + (w * SPLIT_MOMENT_15[15])))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_16_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_16[0] + (w * (SPLIT_MOMENT_16[2] + (w * (SPLIT_MOMENT_16[4] + (w * (SPLIT_MOMENT_16[6] + (w * (SPLIT_MOMENT_16[8] + (w * (SPLIT_MOMENT_16[10] + (w * (SPLIT_MOMENT_16[12] + (w * (SPLIT_MOMENT_16[14] + (w * SPLIT_MOMENT_16[16])))))))))))))))) + (z * (SPLIT_MOMENT_16[1] + (w * (SPLIT_MOMENT_16[3] + (w * (SPLIT_MOMENT_16[5] + (w * (SPLIT_MOMENT_16[7] + (w * (SPLIT_MOMENT_16[9] + (w * (SPLIT_MOMENT_16[11] + (w * (SPLIT_MOMENT_16[13] + (w * SPLIT_MOMENT_16[15])))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_16_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_16[0] + (w * (SPLIT_MOMENT_16[2] + (w * (SPLIT_MOMENT_16[4] + (w * (SPLIT_MOMENT_16[6] + (w * (SPLIT_MOMENT_16[8] + (w * (SPLIT_MOMENT_16[10] + (w * (SPLIT_MOMENT_16[12] + (w * (SPLIT_MOMENT_16[14] + (w * SPLIT_MOMENT_16[16])))))))))))))))) + (z * (SPLIT_MOMENT_16[1] + (w * (SPLIT_MOMENT_16[3] + (w * (SPLIT_MOMENT_16[5] + (w * (SPLIT_MOMENT_16[7] + (w * (SPLIT_MOMENT_16[9] + (w * (SPLIT_MOMENT_16[11] + (w * (SPLIT_MOMENT_16[13] + (w * SPLIT_MOMENT_16[15])))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_17_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_17[0] + (w * (SPLIT_MOMENT_17[2] + (w * (SPLIT_MOMENT_17[4] + (w * (SPLIT_MOMENT_17[6] + (w * (SPLIT_MOMENT_17[8] + (w * (SPLIT_MOMENT_17[10] + (w * (SPLIT_MOMENT_17[12] + (w * (SPLIT_MOMENT_17[14] + (w * SPLIT_MOMENT_17[16])))))))))))))))) + (z * (SPLIT_MOMENT_17[1] + (w * (SPLIT_MOMENT_17[3] + (w * (SPLIT_MOMENT_17[5] + (w * (SPLIT_MOMENT_17[7] + (w * (SPLIT_MOMENT_17[9] + (w * (SPLIT_MOMENT_17[11] + (w * (SPLIT_MOMENT_17[13] + (w * (SPLIT_MOMENT_17[15] + (w * SPLIT_MOMENT_17[17])))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_17_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_17[0] + (w * (SPLIT_MOMENT_17[2] + (w * (SPLIT_MOMENT_17[4] + (w * (SPLIT_MOMENT_17[6] + (w * (SPLIT_MOMENT_17[8] + (w * (SPLIT_MOMENT_17[10] + (w * (SPLIT_MOMENT_17[12] + (w * (SPLIT_MOMENT_17[14] + (w * SPLIT_MOMENT_17[16])))))))))))))))) + (z * (SPLIT_MOMENT_17[1] + (w * (SPLIT_MOMENT_17[3] + (w * (SPLIT_MOMENT_17[5] + (w * (SPLIT_MOMENT_17[7] + (w * (SPLIT_MOMENT_17[9] + (w * (SPLIT_MOMENT_17[11] + (w * (SPLIT_MOMENT_17[13] + (w * (SPLIT_MOMENT_17[15] + (w * SPLIT_MOMENT_17[17])))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_18_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_18[0] + (w * (SPLIT_MOMENT_18[2] + (w * (SPLIT_MOMENT_18[4] + (w * (SPLIT_MOMENT_18[6] + (w * (SPLIT_MOMENT_18[8] + (w * (SPLIT_MOMENT_18[10] + (w * (SPLIT_MOMENT_18[12] + (w * (SPLIT_MOMENT_18[14] + (w * (SPLIT_MOMENT_18[16] + (w * SPLIT_MOMENT_18[18])))))))))))))))))) + (z * (SPLIT_MOMENT_18[1] + (w * (SPLIT_MOMENT_18[3] + (w * (SPLIT_MOMENT_18[5] + (w * (SPLIT_MOMENT_18[7] + (w * (SPLIT_MOMENT_18[9] + (w * (SPLIT_MOMENT_18[11] + (w * (SPLIT_MOMENT_18[13] + (w * (SPLIT_MOMENT_18[15] + (w * SPLIT_MOMENT_18[17])))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_18_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_18[0] + (w * (SPLIT_MOMENT_18[2] + (w * (SPLIT_MOMENT_18[4] + (w * (SPLIT_MOMENT_18[6] + (w * (SPLIT_MOMENT_18[8] + (w * (SPLIT_MOMENT_18[10] + (w * (SPLIT_MOMENT_18[12] + (w * (SPLIT_MOMENT_18[14] + (w * (SPLIT_MOMENT_18[16] + (w * SPLIT_MOMENT_18[18])))))))))))))))))) + (z * (SPLIT_MOMENT_18[1] + (w * (SPLIT_MOMENT_18[3] + (w * (SPLIT_MOMENT_18[5] + (w * (SPLIT_MOMENT_18[7] + (w * (SPLIT_MOMENT_18[9] + (w * (SPLIT_MOMENT_18[11] + (w * (SPLIT_MOMENT_18[13] + (w * (SPLIT_MOMENT_18[15] + (w * SPLIT_MOMENT_18[17])))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_19_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_19[0] + (w * (SPLIT_MOMENT_19[2] + (w * (SPLIT_MOMENT_19[4] + (w * (SPLIT_MOMENT_19[6] + (w * (SPLIT_MOMENT_19[8] + (w * (SPLIT_MOMENT_19[10] + (w * (SPLIT_MOMENT_19[12] + (w * (SPLIT_MOMENT_19[14] + (w * (SPLIT_MOMENT_19[16] + (w * SPLIT_MOMENT_19[18])))))))))))))))))) + (z * (SPLIT_MOMENT_19[1] + (w * (SPLIT_MOMENT_19[3] + (w * (SPLIT_MOMENT_19[5] + (w * (SPLIT_MOMENT_19[7] + (w * (SPLIT_MOMENT_19[9] + (w * (SPLIT_MOMENT_19[11] + (w * (SPLIT_MOMENT_19[13] + (w * (SPLIT_MOMENT_19[15] + (w * (SPLIT_MOMENT_19[17] + (w * SPLIT_MOMENT_19[19])))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_19_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_19[0] + (w * (SPLIT_MOMENT_19[2] + (w * (SPLIT_MOMENT_19[4] + (w * (SPLIT_MOMENT_19[6] + (w * (SPLIT_MOMENT_19[8] + (w * (SPLIT_MOMENT_19[10] + (w * (SPLIT_MOMENT_19[12] + (w * (SPLIT_MOMENT_19[14] + (w * (SPLIT_MOMENT_19[16] + (w * SPLIT_MOMENT_19[18])))))))))))))))))) + (z * (SPLIT_MOMENT_19[1] + (w * (SPLIT_MOMENT_19[3] + (w * (SPLIT_MOMENT_19[5] + (w * (SPLIT_MOMENT_19[7] + (w * (SPLIT_MOMENT_19[9] + (w * (SPLIT_MOMENT_19[11] + (w * (SPLIT_MOMENT_19[13] + (w * (SPLIT_MOMENT_19[15] + (w * (SPLIT_MOMENT_19[17] + (w * SPLIT_MOMENT_19[19])))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_20_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_20[0] + (w * (SPLIT_MOMENT_20[2] + (w * (SPLIT_MOMENT_20[4] + (w * (SPLIT_MOMENT_20[6] + (w * (SPLIT_MOMENT_20[8] + (w * (SPLIT_MOMENT_20[10] + (w * (SPLIT_MOMENT_20[12] + (w * (SPLIT_MOMENT_20[14] + (w * (SPLIT_MOMENT_20[16] + (w * (SPLIT_MOMENT_20[18] + (w * SPLIT_MOMENT_20[20])))))))))))))))))))) + (z * (SPLIT_MOMENT_20[1] + (w * (SPLIT_MOMENT_20[3] + (w * (SPLIT_MOMENT_20[5] + (w * (SPLIT_MOMENT_20[7] + (w * (SPLIT_MOMENT_20[9] + (w * (SPLIT_MOMENT_20[11] + (w * (SPLIT_MOMENT_20[13] + (w * (SPLIT_MOMENT_20[15] + (w * (SPLIT_MOMENT_20[17] + (w * SPLIT_MOMENT_20[19])))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_20_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_20[0] + (w * (SPLIT_MOMENT_20[2] + (w * (SPLIT_MOMENT_20[4] + (w * (SPLIT_MOMENT_20[6] + (w * (SPLIT_MOMENT_20[8] + (w * (SPLIT_MOMENT_20[10] + (w * (SPLIT_MOMENT_20[12] + (w * (SPLIT_MOMENT_20[14] + (w * (SPLIT_MOMENT_20[16] + (w * (SPLIT_MOMENT_20[18] + (w * SPLIT_MOMENT_20[20])))))))))))))))))))) + (z * (SPLIT_MOMENT_20[1] + (w * (SPLIT_MOMENT_20[3] + (w * (SPLIT_MOMENT_20[5] + (w * (SPLIT_MOMENT_20[7] + (w * (SPLIT_MOMENT_20[9] + (w * (SPLIT_MOMENT_20[11] + (w * (SPLIT_MOMENT_20[13] + (w * (SPLIT_MOMENT_20[15] + (w * (SPLIT_MOMENT_20[17] + (w * SPLIT_MOMENT_20[19])))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_21_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_21[0] + (w * (SPLIT_MOMENT_21[2] + (w * (SPLIT_MOMENT_21[4] + (w * (SPLIT_MOMENT_21[6] + (w * (SPLIT_MOMENT_21[8] + (w * (SPLIT_MOMENT_21[10] + (w * (SPLIT_MOMENT_21[12] + (w * (SPLIT_MOMENT_21[14] + (w * (SPLIT_MOMENT_21[16] + (w * (SPLIT_MOMENT_21[18] + (w * SPLIT_MOMENT_21[20])))))))))))))))))))) + (z * (SPLIT_MOMENT_21[1] + (w * (SPLIT_MOMENT_21[3] + (w * (SPLIT_MOMENT_21[5] + (w * (SPLIT_MOMENT_21[7] + (w * (SPLIT_MOMENT_21[9] + (w * (SPLIT_MOMENT_21[11] + (w * (SPLIT_MOMENT_21[13] + (w * (SPLIT_MOMENT_21[15] + (w * (SPLIT_MOMENT_21[17] + (w * (SPLIT_MOMENT_21[19] + (w * SPLIT_MOMENT_21[21])))))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_21_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_21[0] + (w * (SPLIT_MOMENT_21[2] + (w * (SPLIT_MOMENT_21[4] + (w * (SPLIT_MOMENT_21[6] + (w * (SPLIT_MOMENT_21[8] + (w * (SPLIT_MOMENT_21[10] + (w * (SPLIT_MOMENT_21[12] + (w * (SPLIT_MOMENT_21[14] + (w * (SPLIT_MOMENT_21[16] + (w * (SPLIT_MOMENT_21[18] + (w * SPLIT_MOMENT_21[20])))))))))))))))))))) + (z * (SPLIT_MOMENT_21[1] + (w * (SPLIT_MOMENT_21[3] + (w * (SPLIT_MOMENT_21[5] + (w * (SPLIT_MOMENT_21[7] + (w * (SPLIT_MOMENT_21[9] + (w * (SPLIT_MOMENT_21[11] + (w * (SPLIT_MOMENT_21[13] + (w * (SPLIT_MOMENT_21[15] + (w * (SPLIT_MOMENT_21[17] + (w * (SPLIT_MOMENT_21[19] + (w * SPLIT_MOMENT_21[21])))))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_22_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_22[0] + (w * (SPLIT_MOMENT_22[2] + (w * (SPLIT_MOMENT_22[4] + (w * (SPLIT_MOMENT_22[6] + (w * (SPLIT_MOMENT_22[8] + (w * (SPLIT_MOMENT_22[10] + (w * (SPLIT_MOMENT_22[12] + (w * (SPLIT_MOMENT_22[14] + (w * (SPLIT_MOMENT_22[16] + (w * (SPLIT_MOMENT_22[18] + (w * (SPLIT_MOMENT_22[20] + (w * SPLIT_MOMENT_22[22])))))))))))))))))))))) + (z * (SPLIT_MOMENT_22[1] + (w * (SPLIT_MOMENT_22[3] + (w * (SPLIT_MOMENT_22[5] + (w * (SPLIT_MOMENT_22[7] + (w * (SPLIT_MOMENT_22[9] + (w * (SPLIT_MOMENT_22[11] + (w * (SPLIT_MOMENT_22[13] + (w * (SPLIT_MOMENT_22[15] + (w * (SPLIT_MOMENT_22[17] + (w * (SPLIT_MOMENT_22[19] + (w * SPLIT_MOMENT_22[21])))))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_22_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_22[0] + (w * (SPLIT_MOMENT_22[2] + (w * (SPLIT_MOMENT_22[4] + (w * (SPLIT_MOMENT_22[6] + (w * (SPLIT_MOMENT_22[8] + (w * (SPLIT_MOMENT_22[10] + (w * (SPLIT_MOMENT_22[12] + (w * (SPLIT_MOMENT_22[14] + (w * (SPLIT_MOMENT_22[16] + (w * (SPLIT_MOMENT_22[18] + (w * (SPLIT_MOMENT_22[20] + (w * SPLIT_MOMENT_22[22])))))))))))))))))))))) + (z * (SPLIT_MOMENT_22[1] + (w * (SPLIT_MOMENT_22[3] + (w * (SPLIT_MOMENT_22[5] + (w * (SPLIT_MOMENT_22[7] + (w * (SPLIT_MOMENT_22[9] + (w * (SPLIT_MOMENT_22[11] + (w * (SPLIT_MOMENT_22[13] + (w * (SPLIT_MOMENT_22[15] + (w * (SPLIT_MOMENT_22[17] + (w * (SPLIT_MOMENT_22[19] + (w * SPLIT_MOMENT_22[21])))))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def moment_split_23_loop(karr, out):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pm = (SPLIT_MOMENT_23[0] + (w * (SPLIT_MOMENT_23[2] + (w * (SPLIT_MOMENT_23[4] + (w * (SPLIT_MOMENT_23[6] + (w * (SPLIT_MOMENT_23[8] + (w * (SPLIT_MOMENT_23[10] + (w * (SPLIT_MOMENT_23[12] + (w * (SPLIT_MOMENT_23[14] + (w * (SPLIT_MOMENT_23[16] + (w * (SPLIT_MOMENT_23[18] + (w * (SPLIT_MOMENT_23[20] + (w * SPLIT_MOMENT_23[22])))))))))))))))))))))) + (z * (SPLIT_MOMENT_23[1] + (w * (SPLIT_MOMENT_23[3] + (w * (SPLIT_MOMENT_23[5] + (w * (SPLIT_MOMENT_23[7] + (w * (SPLIT_MOMENT_23[9] + (w * (SPLIT_MOMENT_23[11] + (w * (SPLIT_MOMENT_23[13] + (w * (SPLIT_MOMENT_23[15] + (w * (SPLIT_MOMENT_23[17] + (w * (SPLIT_MOMENT_23[19] + (w * (SPLIT_MOMENT_23[21] + (w * SPLIT_MOMENT_23[23])))))))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out[i] = om
    return bad


def moment_split_23_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pm = (SPLIT_MOMENT_23[0] + (w * (SPLIT_MOMENT_23[2] + (w * (SPLIT_MOMENT_23[4] + (w * (SPLIT_MOMENT_23[6] + (w * (SPLIT_MOMENT_23[8] + (w * (SPLIT_MOMENT_23[10] + (w * (SPLIT_MOMENT_23[12] + (w * (SPLIT_MOMENT_23[14] + (w * (SPLIT_MOMENT_23[16] + (w * (SPLIT_MOMENT_23[18] + (w * (SPLIT_MOMENT_23[20] + (w * SPLIT_MOMENT_23[22])))))))))))))))))))))) + (z * (SPLIT_MOMENT_23[1] + (w * (SPLIT_MOMENT_23[3] + (w * (SPLIT_MOMENT_23[5] + (w * (SPLIT_MOMENT_23[7] + (w * (SPLIT_MOMENT_23[9] + (w * (SPLIT_MOMENT_23[11] + (w * (SPLIT_MOMENT_23[13] + (w * (SPLIT_MOMENT_23[15] + (w * (SPLIT_MOMENT_23[17] + (w * (SPLIT_MOMENT_23[19] + (w * (SPLIT_MOMENT_23[21] + (w * SPLIT_MOMENT_23[23])))))))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return om


@jit
def friction_split_22_23_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_22[0] + (w * (SPLIT_FORCE_22[2] + (w * (SPLIT_FORCE_22[4] + (w * (SPLIT_FORCE_22[6] + (w * (SPLIT_FORCE_22[8] + (w * (SPLIT_FORCE_22[10] + (w * (SPLIT_FORCE_22[12] + (w * (SPLIT_FORCE_22[14] + (w * (SPLIT_FORCE_22[16] + (w * (SPLIT_FORCE_22[18] + (w * (SPLIT_FORCE_22[20] + (w * SPLIT_FORCE_22[22])))))))))))))))))))))) + (z * (SPLIT_FORCE_22[1] + (w * (SPLIT_FORCE_22[3] + (w * (SPLIT_FORCE_22[5] + (w * (SPLIT_FORCE_22[7] + (w * (SPLIT_FORCE_22[9] + (w * (SPLIT_FORCE_22[11] + (w * (SPLIT_FORCE_22[13] + (w * (SPLIT_FORCE_22[15] + (w * (SPLIT_FORCE_22[17] + (w * (SPLIT_FORCE_22[19] + (w * SPLIT_FORCE_22[21])))))))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_23[0] + (w * (SPLIT_MOMENT_23[2] + (w * (SPLIT_MOMENT_23[4] + (w * (SPLIT_MOMENT_23[6] + (w * (SPLIT_MOMENT_23[8] + (w * (SPLIT_MOMENT_23[10] + (w * (SPLIT_MOMENT_23[12] + (w * (SPLIT_MOMENT_23[14] + (w * (SPLIT_MOMENT_23[16] + (w * (SPLIT_MOMENT_23[18] + (w * (SPLIT_MOMENT_23[20] + (w * SPLIT_MOMENT_23[22])))))))))))))))))))))) + (z * (SPLIT_MOMENT_23[1] + (w * (SPLIT_MOMENT_23[3] + (w * (SPLIT_MOMENT_23[5] + (w * (SPLIT_MOMENT_23[7] + (w * (SPLIT_MOMENT_23[9] + (w * (SPLIT_MOMENT_23[11] + (w * (SPLIT_MOMENT_23[13] + (w * (SPLIT_MOMENT_23[15] + (w * (SPLIT_MOMENT_23[17] + (w * (SPLIT_MOMENT_23[19] + (w * (SPLIT_MOMENT_23[21] + (w * SPLIT_MOMENT_23[23])))))))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_22_23_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_22[0] + (w * (SPLIT_FORCE_22[2] + (w * (SPLIT_FORCE_22[4] + (w * (SPLIT_FORCE_22[6] + (w * (SPLIT_FORCE_22[8] + (w * (SPLIT_FORCE_22[10] + (w * (SPLIT_FORCE_22[12] + (w * (SPLIT_FORCE_22[14] + (w * (SPLIT_FORCE_22[16] + (w * (SPLIT_FORCE_22[18] + (w * (SPLIT_FORCE_22[20] + (w * SPLIT_FORCE_22[22])))))))))))))))))))))) + (z * (SPLIT_FORCE_22[1] + (w * (SPLIT_FORCE_22[3] + (w * (SPLIT_FORCE_22[5] + (w * (SPLIT_FORCE_22[7] + (w * (SPLIT_FORCE_22[9] + (w * (SPLIT_FORCE_22[11] + (w * (SPLIT_FORCE_22[13] + (w * (SPLIT_FORCE_22[15] + (w * (SPLIT_FORCE_22[17] + (w * (SPLIT_FORCE_22[19] + (w * SPLIT_FORCE_22[21])))))))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_23[0] + (w * (SPLIT_MOMENT_23[2] + (w * (SPLIT_MOMENT_23[4] + (w * (SPLIT_MOMENT_23[6] + (w * (SPLIT_MOMENT_23[8] + (w * (SPLIT_MOMENT_23[10] + (w * (SPLIT_MOMENT_23[12] + (w * (SPLIT_MOMENT_23[14] + (w * (SPLIT_MOMENT_23[16] + (w * (SPLIT_MOMENT_23[18] + (w * (SPLIT_MOMENT_23[20] + (w * SPLIT_MOMENT_23[22])))))))))))))))))))))) + (z * (SPLIT_MOMENT_23[1] + (w * (SPLIT_MOMENT_23[3] + (w * (SPLIT_MOMENT_23[5] + (w * (SPLIT_MOMENT_23[7] + (w * (SPLIT_MOMENT_23[9] + (w * (SPLIT_MOMENT_23[11] + (w * (SPLIT_MOMENT_23[13] + (w * (SPLIT_MOMENT_23[15] + (w * (SPLIT_MOMENT_23[17] + (w * (SPLIT_MOMENT_23[19] + (w * (SPLIT_MOMENT_23[21] + (w * SPLIT_MOMENT_23[23])))))))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_21_23_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_21[0] + (w * (SPLIT_FORCE_21[2] + (w * (SPLIT_FORCE_21[4] + (w * (SPLIT_FORCE_21[6] + (w * (SPLIT_FORCE_21[8] + (w * (SPLIT_FORCE_21[10] + (w * (SPLIT_FORCE_21[12] + (w * (SPLIT_FORCE_21[14] + (w * (SPLIT_FORCE_21[16] + (w * (SPLIT_FORCE_21[18] + (w * SPLIT_FORCE_21[20])))))))))))))))))))) + (z * (SPLIT_FORCE_21[1] + (w * (SPLIT_FORCE_21[3] + (w * (SPLIT_FORCE_21[5] + (w * (SPLIT_FORCE_21[7] + (w * (SPLIT_FORCE_21[9] + (w * (SPLIT_FORCE_21[11] + (w * (SPLIT_FORCE_21[13] + (w * (SPLIT_FORCE_21[15] + (w * (SPLIT_FORCE_21[17] + (w * (SPLIT_FORCE_21[19] + (w * SPLIT_FORCE_21[21])))))))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_23[0] + (w * (SPLIT_MOMENT_23[2] + (w * (SPLIT_MOMENT_23[4] + (w * (SPLIT_MOMENT_23[6] + (w * (SPLIT_MOMENT_23[8] + (w * (SPLIT_MOMENT_23[10] + (w * (SPLIT_MOMENT_23[12] + (w * (SPLIT_MOMENT_23[14] + (w * (SPLIT_MOMENT_23[16] + (w * (SPLIT_MOMENT_23[18] + (w * (SPLIT_MOMENT_23[20] + (w * SPLIT_MOMENT_23[22])))))))))))))))))))))) + (z * (SPLIT_MOMENT_23[1] + (w * (SPLIT_MOMENT_23[3] + (w * (SPLIT_MOMENT_23[5] + (w * (SPLIT_MOMENT_23[7] + (w * (SPLIT_MOMENT_23[9] + (w * (SPLIT_MOMENT_23[11] + (w * (SPLIT_MOMENT_23[13] + (w * (SPLIT_MOMENT_23[15] + (w * (SPLIT_MOMENT_23[17] + (w * (SPLIT_MOMENT_23[19] + (w * (SPLIT_MOMENT_23[21] + (w * SPLIT_MOMENT_23[23])))))))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_21_23_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_21[0] + (w * (SPLIT_FORCE_21[2] + (w * (SPLIT_FORCE_21[4] + (w * (SPLIT_FORCE_21[6] + (w * (SPLIT_FORCE_21[8] + (w * (SPLIT_FORCE_21[10] + (w * (SPLIT_FORCE_21[12] + (w * (SPLIT_FORCE_21[14] + (w * (SPLIT_FORCE_21[16] + (w * (SPLIT_FORCE_21[18] + (w * SPLIT_FORCE_21[20])))))))))))))))))))) + (z * (SPLIT_FORCE_21[1] + (w * (SPLIT_FORCE_21[3] + (w * (SPLIT_FORCE_21[5] + (w * (SPLIT_FORCE_21[7] + (w * (SPLIT_FORCE_21[9] + (w * (SPLIT_FORCE_21[11] + (w * (SPLIT_FORCE_21[13] + (w * (SPLIT_FORCE_21[15] + (w * (SPLIT_FORCE_21[17] + (w * (SPLIT_FORCE_21[19] + (w * SPLIT_FORCE_21[21])))))))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_23[0] + (w * (SPLIT_MOMENT_23[2] + (w * (SPLIT_MOMENT_23[4] + (w * (SPLIT_MOMENT_23[6] + (w * (SPLIT_MOMENT_23[8] + (w * (SPLIT_MOMENT_23[10] + (w * (SPLIT_MOMENT_23[12] + (w * (SPLIT_MOMENT_23[14] + (w * (SPLIT_MOMENT_23[16] + (w * (SPLIT_MOMENT_23[18] + (w * (SPLIT_MOMENT_23[20] + (w * SPLIT_MOMENT_23[22])))))))))))))))))))))) + (z * (SPLIT_MOMENT_23[1] + (w * (SPLIT_MOMENT_23[3] + (w * (SPLIT_MOMENT_23[5] + (w * (SPLIT_MOMENT_23[7] + (w * (SPLIT_MOMENT_23[9] + (w * (SPLIT_MOMENT_23[11] + (w * (SPLIT_MOMENT_23[13] + (w * (SPLIT_MOMENT_23[15] + (w * (SPLIT_MOMENT_23[17] + (w * (SPLIT_MOMENT_23[19] + (w * (SPLIT_MOMENT_23[21] + (w * SPLIT_MOMENT_23[23])))))))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_21_22_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_21[0] + (w * (SPLIT_FORCE_21[2] + (w * (SPLIT_FORCE_21[4] + (w * (SPLIT_FORCE_21[6] + (w * (SPLIT_FORCE_21[8] + (w * (SPLIT_FORCE_21[10] + (w * (SPLIT_FORCE_21[12] + (w * (SPLIT_FORCE_21[14] + (w * (SPLIT_FORCE_21[16] + (w * (SPLIT_FORCE_21[18] + (w * SPLIT_FORCE_21[20])))))))))))))))))))) + (z * (SPLIT_FORCE_21[1] + (w * (SPLIT_FORCE_21[3] + (w * (SPLIT_FORCE_21[5] + (w * (SPLIT_FORCE_21[7] + (w * (SPLIT_FORCE_21[9] + (w * (SPLIT_FORCE_21[11] + (w * (SPLIT_FORCE_21[13] + (w * (SPLIT_FORCE_21[15] + (w * (SPLIT_FORCE_21[17] + (w * (SPLIT_FORCE_21[19] + (w * SPLIT_FORCE_21[21])))))))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_22[0] + (w * (SPLIT_MOMENT_22[2] + (w * (SPLIT_MOMENT_22[4] + (w * (SPLIT_MOMENT_22[6] + (w * (SPLIT_MOMENT_22[8] + (w * (SPLIT_MOMENT_22[10] + (w * (SPLIT_MOMENT_22[12] + (w * (SPLIT_MOMENT_22[14] + (w * (SPLIT_MOMENT_22[16] + (w * (SPLIT_MOMENT_22[18] + (w * (SPLIT_MOMENT_22[20] + (w * SPLIT_MOMENT_22[22])))))))))))))))))))))) + (z * (SPLIT_MOMENT_22[1] + (w * (SPLIT_MOMENT_22[3] + (w * (SPLIT_MOMENT_22[5] + (w * (SPLIT_MOMENT_22[7] + (w * (SPLIT_MOMENT_22[9] + (w * (SPLIT_MOMENT_22[11] + (w * (SPLIT_MOMENT_22[13] + (w * (SPLIT_MOMENT_22[15] + (w * (SPLIT_MOMENT_22[17] + (w * (SPLIT_MOMENT_22[19] + (w * SPLIT_MOMENT_22[21])))))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_21_22_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_21[0] + (w * (SPLIT_FORCE_21[2] + (w * (SPLIT_FORCE_21[4] + (w * (SPLIT_FORCE_21[6] + (w * (SPLIT_FORCE_21[8] + (w * (SPLIT_FORCE_21[10] + (w * (SPLIT_FORCE_21[12] + (w * (SPLIT_FORCE_21[14] + (w * (SPLIT_FORCE_21[16] + (w * (SPLIT_FORCE_21[18] + (w * SPLIT_FORCE_21[20])))))))))))))))))))) + (z * (SPLIT_FORCE_21[1] + (w * (SPLIT_FORCE_21[3] + (w * (SPLIT_FORCE_21[5] + (w * (SPLIT_FORCE_21[7] + (w * (SPLIT_FORCE_21[9] + (w * (SPLIT_FORCE_21[11] + (w * (SPLIT_FORCE_21[13] + (w * (SPLIT_FORCE_21[15] + (w * (SPLIT_FORCE_21[17] + (w * (SPLIT_FORCE_21[19] + (w * SPLIT_FORCE_21[21])))))))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_22[0] + (w * (SPLIT_MOMENT_22[2] + (w * (SPLIT_MOMENT_22[4] + (w * (SPLIT_MOMENT_22[6] + (w * (SPLIT_MOMENT_22[8] + (w * (SPLIT_MOMENT_22[10] + (w * (SPLIT_MOMENT_22[12] + (w * (SPLIT_MOMENT_22[14] + (w * (SPLIT_MOMENT_22[16] + (w * (SPLIT_MOMENT_22[18] + (w * (SPLIT_MOMENT_22[20] + (w * SPLIT_MOMENT_22[22])))))))))))))))))))))) + (z * (SPLIT_MOMENT_22[1] + (w * (SPLIT_MOMENT_22[3] + (w * (SPLIT_MOMENT_22[5] + (w * (SPLIT_MOMENT_22[7] + (w * (SPLIT_MOMENT_22[9] + (w * (SPLIT_MOMENT_22[11] + (w * (SPLIT_MOMENT_22[13] + (w * (SPLIT_MOMENT_22[15] + (w * (SPLIT_MOMENT_22[17] + (w * (SPLIT_MOMENT_22[19] + (w * SPLIT_MOMENT_22[21])))))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_20_22_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_20[0] + (w * (SPLIT_FORCE_20[2] + (w * (SPLIT_FORCE_20[4] + (w * (SPLIT_FORCE_20[6] + (w * (SPLIT_FORCE_20[8] + (w * (SPLIT_FORCE_20[10] + (w * (SPLIT_FORCE_20[12] + (w * (SPLIT_FORCE_20[14] + (w * (SPLIT_FORCE_20[16] + (w * (SPLIT_FORCE_20[18] + (w * SPLIT_FORCE_20[20])))))))))))))))))))) + (z * (SPLIT_FORCE_20[1] + (w * (SPLIT_FORCE_20[3] + (w * (SPLIT_FORCE_20[5] + (w * (SPLIT_FORCE_20[7] + (w * (SPLIT_FORCE_20[9] + (w * (SPLIT_FORCE_20[11] + (w * (SPLIT_FORCE_20[13] + (w * (SPLIT_FORCE_20[15] + (w * (SPLIT_FORCE_20[17] + (w * SPLIT_FORCE_20[19])))))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_22[0] + (w * (SPLIT_MOMENT_22[2] + (w * (SPLIT_MOMENT_22[4] + (w * (SPLIT_MOMENT_22[6] + (w * (SPLIT_MOMENT_22[8] + (w * (SPLIT_MOMENT_22[10] + (w * (SPLIT_MOMENT_22[12] + (w * (SPLIT_MOMENT_22[14] + (w * (SPLIT_MOMENT_22[16] + (w * (SPLIT_MOMENT_22[18] + (w * (SPLIT_MOMENT_22[20] + (w * SPLIT_MOMENT_22[22])))))))))))))))))))))) + (z * (SPLIT_MOMENT_22[1] + (w * (SPLIT_MOMENT_22[3] + (w * (SPLIT_MOMENT_22[5] + (w * (SPLIT_MOMENT_22[7] + (w * (SPLIT_MOMENT_22[9] + (w * (SPLIT_MOMENT_22[11] + (w * (SPLIT_MOMENT_22[13] + (w * (SPLIT_MOMENT_22[15] + (w * (SPLIT_MOMENT_22[17] + (w * (SPLIT_MOMENT_22[19] + (w * SPLIT_MOMENT_22[21])))))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_20_22_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_20[0] + (w * (SPLIT_FORCE_20[2] + (w * (SPLIT_FORCE_20[4] + (w * (SPLIT_FORCE_20[6] + (w * (SPLIT_FORCE_20[8] + (w * (SPLIT_FORCE_20[10] + (w * (SPLIT_FORCE_20[12] + (w * (SPLIT_FORCE_20[14] + (w * (SPLIT_FORCE_20[16] + (w * (SPLIT_FORCE_20[18] + (w * SPLIT_FORCE_20[20])))))))))))))))))))) + (z * (SPLIT_FORCE_20[1] + (w * (SPLIT_FORCE_20[3] + (w * (SPLIT_FORCE_20[5] + (w * (SPLIT_FORCE_20[7] + (w * (SPLIT_FORCE_20[9] + (w * (SPLIT_FORCE_20[11] + (w * (SPLIT_FORCE_20[13] + (w * (SPLIT_FORCE_20[15] + (w * (SPLIT_FORCE_20[17] + (w * SPLIT_FORCE_20[19])))))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_22[0] + (w * (SPLIT_MOMENT_22[2] + (w * (SPLIT_MOMENT_22[4] + (w * (SPLIT_MOMENT_22[6] + (w * (SPLIT_MOMENT_22[8] + (w * (SPLIT_MOMENT_22[10] + (w * (SPLIT_MOMENT_22[12] + (w * (SPLIT_MOMENT_22[14] + (w * (SPLIT_MOMENT_22[16] + (w * (SPLIT_MOMENT_22[18] + (w * (SPLIT_MOMENT_22[20] + (w * SPLIT_MOMENT_22[22])))))))))))))))))))))) + (z * (SPLIT_MOMENT_22[1] + (w * (SPLIT_MOMENT_22[3] + (w * (SPLIT_MOMENT_22[5] + (w * (SPLIT_MOMENT_22[7] + (w * (SPLIT_MOMENT_22[9] + (w * (SPLIT_MOMENT_22[11] + (w * (SPLIT_MOMENT_22[13] + (w * (SPLIT_MOMENT_22[15] + (w * (SPLIT_MOMENT_22[17] + (w * (SPLIT_MOMENT_22[19] + (w * SPLIT_MOMENT_22[21])))))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_20_21_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_20[0] + (w * (SPLIT_FORCE_20[2] + (w * (SPLIT_FORCE_20[4] + (w * (SPLIT_FORCE_20[6] + (w * (SPLIT_FORCE_20[8] + (w * (SPLIT_FORCE_20[10] + (w * (SPLIT_FORCE_20[12] + (w * (SPLIT_FORCE_20[14] + (w * (SPLIT_FORCE_20[16] + (w * (SPLIT_FORCE_20[18] + (w * SPLIT_FORCE_20[20])))))))))))))))))))) + (z * (SPLIT_FORCE_20[1] + (w * (SPLIT_FORCE_20[3] + (w * (SPLIT_FORCE_20[5] + (w * (SPLIT_FORCE_20[7] + (w * (SPLIT_FORCE_20[9] + (w * (SPLIT_FORCE_20[11] + (w * (SPLIT_FORCE_20[13] + (w * (SPLIT_FORCE_20[15] + (w * (SPLIT_FORCE_20[17] + (w * SPLIT_FORCE_20[19])))))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_21[0] + (w * (SPLIT_MOMENT_21[2] + (w * (SPLIT_MOMENT_21[4] + (w * (SPLIT_MOMENT_21[6] + (w * (SPLIT_MOMENT_21[8] + (w * (SPLIT_MOMENT_21[10] + (w * (SPLIT_MOMENT_21[12] + (w * (SPLIT_MOMENT_21[14] + (w * (SPLIT_MOMENT_21[16] + (w * (SPLIT_MOMENT_21[18] + (w * SPLIT_MOMENT_21[20])))))))))))))))))))) + (z * (SPLIT_MOMENT_21[1] + (w * (SPLIT_MOMENT_21[3] + (w * (SPLIT_MOMENT_21[5] + (w * (SPLIT_MOMENT_21[7] + (w * (SPLIT_MOMENT_21[9] + (w * (SPLIT_MOMENT_21[11] + (w * (SPLIT_MOMENT_21[13] + (w * (SPLIT_MOMENT_21[15] + (w * (SPLIT_MOMENT_21[17] + (w * (SPLIT_MOMENT_21[19] + (w * SPLIT_MOMENT_21[21])))))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_20_21_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_20[0] + (w * (SPLIT_FORCE_20[2] + (w * (SPLIT_FORCE_20[4] + (w * (SPLIT_FORCE_20[6] + (w * (SPLIT_FORCE_20[8] + (w * (SPLIT_FORCE_20[10] + (w * (SPLIT_FORCE_20[12] + (w * (SPLIT_FORCE_20[14] + (w * (SPLIT_FORCE_20[16] + (w * (SPLIT_FORCE_20[18] + (w * SPLIT_FORCE_20[20])))))))))))))))))))) + (z * (SPLIT_FORCE_20[1] + (w * (SPLIT_FORCE_20[3] + (w * (SPLIT_FORCE_20[5] + (w * (SPLIT_FORCE_20[7] + (w * (SPLIT_FORCE_20[9] + (w * (SPLIT_FORCE_20[11] + (w * (SPLIT_FORCE_20[13] + (w * (SPLIT_FORCE_20[15] + (w * (SPLIT_FORCE_20[17] + (w * SPLIT_FORCE_20[19])))))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_21[0] + (w * (SPLIT_MOMENT_21[2] + (w * (SPLIT_MOMENT_21[4] + (w * (SPLIT_MOMENT_21[6] + (w * (SPLIT_MOMENT_21[8] + (w * (SPLIT_MOMENT_21[10] + (w * (SPLIT_MOMENT_21[12] + (w * (SPLIT_MOMENT_21[14] + (w * (SPLIT_MOMENT_21[16] + (w * (SPLIT_MOMENT_21[18] + (w * SPLIT_MOMENT_21[20])))))))))))))))))))) + (z * (SPLIT_MOMENT_21[1] + (w * (SPLIT_MOMENT_21[3] + (w * (SPLIT_MOMENT_21[5] + (w * (SPLIT_MOMENT_21[7] + (w * (SPLIT_MOMENT_21[9] + (w * (SPLIT_MOMENT_21[11] + (w * (SPLIT_MOMENT_21[13] + (w * (SPLIT_MOMENT_21[15] + (w * (SPLIT_MOMENT_21[17] + (w * (SPLIT_MOMENT_21[19] + (w * SPLIT_MOMENT_21[21])))))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_19_21_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_19[0] + (w * (SPLIT_FORCE_19[2] + (w * (SPLIT_FORCE_19[4] + (w * (SPLIT_FORCE_19[6] + (w * (SPLIT_FORCE_19[8] + (w * (SPLIT_FORCE_19[10] + (w * (SPLIT_FORCE_19[12] + (w * (SPLIT_FORCE_19[14] + (w * (SPLIT_FORCE_19[16] + (w * SPLIT_FORCE_19[18])))))))))))))))))) + (z * (SPLIT_FORCE_19[1] + (w * (SPLIT_FORCE_19[3] + (w * (SPLIT_FORCE_19[5] + (w * (SPLIT_FORCE_19[7] + (w * (SPLIT_FORCE_19[9] + (w * (SPLIT_FORCE_19[11] + (w * (SPLIT_FORCE_19[13] + (w * (SPLIT_FORCE_19[15] + (w * (SPLIT_FORCE_19[17] + (w * SPLIT_FORCE_19[19])))))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_21[0] + (w * (SPLIT_MOMENT_21[2] + (w * (SPLIT_MOMENT_21[4] + (w * (SPLIT_MOMENT_21[6] + (w * (SPLIT_MOMENT_21[8] + (w * (SPLIT_MOMENT_21[10] + (w * (SPLIT_MOMENT_21[12] + (w * (SPLIT_MOMENT_21[14] + (w * (SPLIT_MOMENT_21[16] + (w * (SPLIT_MOMENT_21[18] + (w * SPLIT_MOMENT_21[20])))))))))))))))))))) + (z * (SPLIT_MOMENT_21[1] + (w * (SPLIT_MOMENT_21[3] + (w * (SPLIT_MOMENT_21[5] + (w * (SPLIT_MOMENT_21[7] + (w * (SPLIT_MOMENT_21[9] + (w * (SPLIT_MOMENT_21[11] + (w * (SPLIT_MOMENT_21[13] + (w * (SPLIT_MOMENT_21[15] + (w * (SPLIT_MOMENT_21[17] + (w * (SPLIT_MOMENT_21[19] + (w * SPLIT_MOMENT_21[21])))))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_19_21_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_19[0] + (w * (SPLIT_FORCE_19[2] + (w * (SPLIT_FORCE_19[4] + (w * (SPLIT_FORCE_19[6] + (w * (SPLIT_FORCE_19[8] + (w * (SPLIT_FORCE_19[10] + (w * (SPLIT_FORCE_19[12] + (w * (SPLIT_FORCE_19[14] + (w * (SPLIT_FORCE_19[16] + (w * SPLIT_FORCE_19[18])))))))))))))))))) + (z * (SPLIT_FORCE_19[1] + (w * (SPLIT_FORCE_19[3] + (w * (SPLIT_FORCE_19[5] + (w * (SPLIT_FORCE_19[7] + (w * (SPLIT_FORCE_19[9] + (w * (SPLIT_FORCE_19[11] + (w * (SPLIT_FORCE_19[13] + (w * (SPLIT_FORCE_19[15] + (w * (SPLIT_FORCE_19[17] + (w * SPLIT_FORCE_19[19])))))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_21[0] + (w * (SPLIT_MOMENT_21[2] + (w * (SPLIT_MOMENT_21[4] + (w * (SPLIT_MOMENT_21[6] + (w * (SPLIT_MOMENT_21[8] + (w * (SPLIT_MOMENT_21[10] + (w * (SPLIT_MOMENT_21[12] + (w * (SPLIT_MOMENT_21[14] + (w * (SPLIT_MOMENT_21[16] + (w * (SPLIT_MOMENT_21[18] + (w * SPLIT_MOMENT_21[20])))))))))))))))))))) + (z * (SPLIT_MOMENT_21[1] + (w * (SPLIT_MOMENT_21[3] + (w * (SPLIT_MOMENT_21[5] + (w * (SPLIT_MOMENT_21[7] + (w * (SPLIT_MOMENT_21[9] + (w * (SPLIT_MOMENT_21[11] + (w * (SPLIT_MOMENT_21[13] + (w * (SPLIT_MOMENT_21[15] + (w * (SPLIT_MOMENT_21[17] + (w * (SPLIT_MOMENT_21[19] + (w * SPLIT_MOMENT_21[21])))))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_19_20_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_19[0] + (w * (SPLIT_FORCE_19[2] + (w * (SPLIT_FORCE_19[4] + (w * (SPLIT_FORCE_19[6] + (w * (SPLIT_FORCE_19[8] + (w * (SPLIT_FORCE_19[10] + (w * (SPLIT_FORCE_19[12] + (w * (SPLIT_FORCE_19[14] + (w * (SPLIT_FORCE_19[16] + (w * SPLIT_FORCE_19[18])))))))))))))))))) + (z * (SPLIT_FORCE_19[1] + (w * (SPLIT_FORCE_19[3] + (w * (SPLIT_FORCE_19[5] + (w * (SPLIT_FORCE_19[7] + (w * (SPLIT_FORCE_19[9] + (w * (SPLIT_FORCE_19[11] + (w * (SPLIT_FORCE_19[13] + (w * (SPLIT_FORCE_19[15] + (w * (SPLIT_FORCE_19[17] + (w * SPLIT_FORCE_19[19])))))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_20[0] + (w * (SPLIT_MOMENT_20[2] + (w * (SPLIT_MOMENT_20[4] + (w * (SPLIT_MOMENT_20[6] + (w * (SPLIT_MOMENT_20[8] + (w * (SPLIT_MOMENT_20[10] + (w * (SPLIT_MOMENT_20[12] + (w * (SPLIT_MOMENT_20[14] + (w * (SPLIT_MOMENT_20[16] + (w * (SPLIT_MOMENT_20[18] + (w * SPLIT_MOMENT_20[20])))))))))))))))))))) + (z * (SPLIT_MOMENT_20[1] + (w * (SPLIT_MOMENT_20[3] + (w * (SPLIT_MOMENT_20[5] + (w * (SPLIT_MOMENT_20[7] + (w * (SPLIT_MOMENT_20[9] + (w * (SPLIT_MOMENT_20[11] + (w * (SPLIT_MOMENT_20[13] + (w * (SPLIT_MOMENT_20[15] + (w * (SPLIT_MOMENT_20[17] + (w * SPLIT_MOMENT_20[19])))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_19_20_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_19[0] + (w * (SPLIT_FORCE_19[2] + (w * (SPLIT_FORCE_19[4] + (w * (SPLIT_FORCE_19[6] + (w * (SPLIT_FORCE_19[8] + (w * (SPLIT_FORCE_19[10] + (w * (SPLIT_FORCE_19[12] + (w * (SPLIT_FORCE_19[14] + (w * (SPLIT_FORCE_19[16] + (w * SPLIT_FORCE_19[18])))))))))))))))))) + (z * (SPLIT_FORCE_19[1] + (w * (SPLIT_FORCE_19[3] + (w * (SPLIT_FORCE_19[5] + (w * (SPLIT_FORCE_19[7] + (w * (SPLIT_FORCE_19[9] + (w * (SPLIT_FORCE_19[11] + (w * (SPLIT_FORCE_19[13] + (w * (SPLIT_FORCE_19[15] + (w * (SPLIT_FORCE_19[17] + (w * SPLIT_FORCE_19[19])))))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_20[0] + (w * (SPLIT_MOMENT_20[2] + (w * (SPLIT_MOMENT_20[4] + (w * (SPLIT_MOMENT_20[6] + (w * (SPLIT_MOMENT_20[8] + (w * (SPLIT_MOMENT_20[10] + (w * (SPLIT_MOMENT_20[12] + (w * (SPLIT_MOMENT_20[14] + (w * (SPLIT_MOMENT_20[16] + (w * (SPLIT_MOMENT_20[18] + (w * SPLIT_MOMENT_20[20])))))))))))))))))))) + (z * (SPLIT_MOMENT_20[1] + (w * (SPLIT_MOMENT_20[3] + (w * (SPLIT_MOMENT_20[5] + (w * (SPLIT_MOMENT_20[7] + (w * (SPLIT_MOMENT_20[9] + (w * (SPLIT_MOMENT_20[11] + (w * (SPLIT_MOMENT_20[13] + (w * (SPLIT_MOMENT_20[15] + (w * (SPLIT_MOMENT_20[17] + (w * SPLIT_MOMENT_20[19])))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_18_20_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_18[0] + (w * (SPLIT_FORCE_18[2] + (w * (SPLIT_FORCE_18[4] + (w * (SPLIT_FORCE_18[6] + (w * (SPLIT_FORCE_18[8] + (w * (SPLIT_FORCE_18[10] + (w * (SPLIT_FORCE_18[12] + (w * (SPLIT_FORCE_18[14] + (w * (SPLIT_FORCE_18[16] + (w * SPLIT_FORCE_18[18])))))))))))))))))) + (z * (SPLIT_FORCE_18[1] + (w * (SPLIT_FORCE_18[3] + (w * (SPLIT_FORCE_18[5] + (w * (SPLIT_FORCE_18[7] + (w * (SPLIT_FORCE_18[9] + (w * (SPLIT_FORCE_18[11] + (w * (SPLIT_FORCE_18[13] + (w * (SPLIT_FORCE_18[15] + (w * SPLIT_FORCE_18[17])))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_20[0] + (w * (SPLIT_MOMENT_20[2] + (w * (SPLIT_MOMENT_20[4] + (w * (SPLIT_MOMENT_20[6] + (w * (SPLIT_MOMENT_20[8] + (w * (SPLIT_MOMENT_20[10] + (w * (SPLIT_MOMENT_20[12] + (w * (SPLIT_MOMENT_20[14] + (w * (SPLIT_MOMENT_20[16] + (w * (SPLIT_MOMENT_20[18] + (w * SPLIT_MOMENT_20[20])))))))))))))))))))) + (z * (SPLIT_MOMENT_20[1] + (w * (SPLIT_MOMENT_20[3] + (w * (SPLIT_MOMENT_20[5] + (w * (SPLIT_MOMENT_20[7] + (w * (SPLIT_MOMENT_20[9] + (w * (SPLIT_MOMENT_20[11] + (w * (SPLIT_MOMENT_20[13] + (w * (SPLIT_MOMENT_20[15] + (w * (SPLIT_MOMENT_20[17] + (w * SPLIT_MOMENT_20[19])))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_18_20_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_18[0] + (w * (SPLIT_FORCE_18[2] + (w * (SPLIT_FORCE_18[4] + (w * (SPLIT_FORCE_18[6] + (w * (SPLIT_FORCE_18[8] + (w * (SPLIT_FORCE_18[10] + (w * (SPLIT_FORCE_18[12] + (w * (SPLIT_FORCE_18[14] + (w * (SPLIT_FORCE_18[16] + (w * SPLIT_FORCE_18[18])))))))))))))))))) + (z * (SPLIT_FORCE_18[1] + (w * (SPLIT_FORCE_18[3] + (w * (SPLIT_FORCE_18[5] + (w * (SPLIT_FORCE_18[7] + (w * (SPLIT_FORCE_18[9] + (w * (SPLIT_FORCE_18[11] + (w * (SPLIT_FORCE_18[13] + (w * (SPLIT_FORCE_18[15] + (w * SPLIT_FORCE_18[17])))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_20[0] + (w * (SPLIT_MOMENT_20[2] + (w * (SPLIT_MOMENT_20[4] + (w * (SPLIT_MOMENT_20[6] + (w * (SPLIT_MOMENT_20[8] + (w * (SPLIT_MOMENT_20[10] + (w * (SPLIT_MOMENT_20[12] + (w * (SPLIT_MOMENT_20[14] + (w * (SPLIT_MOMENT_20[16] + (w * (SPLIT_MOMENT_20[18] + (w * SPLIT_MOMENT_20[20])))))))))))))))))))) + (z * (SPLIT_MOMENT_20[1] + (w * (SPLIT_MOMENT_20[3] + (w * (SPLIT_MOMENT_20[5] + (w * (SPLIT_MOMENT_20[7] + (w * (SPLIT_MOMENT_20[9] + (w * (SPLIT_MOMENT_20[11] + (w * (SPLIT_MOMENT_20[13] + (w * (SPLIT_MOMENT_20[15] + (w * (SPLIT_MOMENT_20[17] + (w * SPLIT_MOMENT_20[19])))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_18_19_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_18[0] + (w * (SPLIT_FORCE_18[2] + (w * (SPLIT_FORCE_18[4] + (w * (SPLIT_FORCE_18[6] + (w * (SPLIT_FORCE_18[8] + (w * (SPLIT_FORCE_18[10] + (w * (SPLIT_FORCE_18[12] + (w * (SPLIT_FORCE_18[14] + (w * (SPLIT_FORCE_18[16] + (w * SPLIT_FORCE_18[18])))))))))))))))))) + (z * (SPLIT_FORCE_18[1] + (w * (SPLIT_FORCE_18[3] + (w * (SPLIT_FORCE_18[5] + (w * (SPLIT_FORCE_18[7] + (w * (SPLIT_FORCE_18[9] + (w * (SPLIT_FORCE_18[11] + (w * (SPLIT_FORCE_18[13] + (w * (SPLIT_FORCE_18[15] + (w * SPLIT_FORCE_18[17])))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_19[0] + (w * (SPLIT_MOMENT_19[2] + (w * (SPLIT_MOMENT_19[4] + (w * (SPLIT_MOMENT_19[6] + (w * (SPLIT_MOMENT_19[8] + (w * (SPLIT_MOMENT_19[10] + (w * (SPLIT_MOMENT_19[12] + (w * (SPLIT_MOMENT_19[14] + (w * (SPLIT_MOMENT_19[16] + (w * SPLIT_MOMENT_19[18])))))))))))))))))) + (z * (SPLIT_MOMENT_19[1] + (w * (SPLIT_MOMENT_19[3] + (w * (SPLIT_MOMENT_19[5] + (w * (SPLIT_MOMENT_19[7] + (w * (SPLIT_MOMENT_19[9] + (w * (SPLIT_MOMENT_19[11] + (w * (SPLIT_MOMENT_19[13] + (w * (SPLIT_MOMENT_19[15] + (w * (SPLIT_MOMENT_19[17] + (w * SPLIT_MOMENT_19[19])))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_18_19_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_18[0] + (w * (SPLIT_FORCE_18[2] + (w * (SPLIT_FORCE_18[4] + (w * (SPLIT_FORCE_18[6] + (w * (SPLIT_FORCE_18[8] + (w * (SPLIT_FORCE_18[10] + (w * (SPLIT_FORCE_18[12] + (w * (SPLIT_FORCE_18[14] + (w * (SPLIT_FORCE_18[16] + (w * SPLIT_FORCE_18[18])))))))))))))))))) + (z * (SPLIT_FORCE_18[1] + (w * (SPLIT_FORCE_18[3] + (w * (SPLIT_FORCE_18[5] + (w * (SPLIT_FORCE_18[7] + (w * (SPLIT_FORCE_18[9] + (w * (SPLIT_FORCE_18[11] + (w * (SPLIT_FORCE_18[13] + (w * (SPLIT_FORCE_18[15] + (w * SPLIT_FORCE_18[17])))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_19[0] + (w * (SPLIT_MOMENT_19[2] + (w * (SPLIT_MOMENT_19[4] + (w * (SPLIT_MOMENT_19[6] + (w * (SPLIT_MOMENT_19[8] + (w * (SPLIT_MOMENT_19[10] + (w * (SPLIT_MOMENT_19[12] + (w * (SPLIT_MOMENT_19[14] + (w * (SPLIT_MOMENT_19[16] + (w * SPLIT_MOMENT_19[18])))))))))))))))))) + (z * (SPLIT_MOMENT_19[1] + (w * (SPLIT_MOMENT_19[3] + (w * (SPLIT_MOMENT_19[5] + (w * (SPLIT_MOMENT_19[7] + (w * (SPLIT_MOMENT_19[9] + (w * (SPLIT_MOMENT_19[11] + (w * (SPLIT_MOMENT_19[13] + (w * (SPLIT_MOMENT_19[15] + (w * (SPLIT_MOMENT_19[17] + (w * SPLIT_MOMENT_19[19])))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_17_19_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_17[0] + (w * (SPLIT_FORCE_17[2] + (w * (SPLIT_FORCE_17[4] + (w * (SPLIT_FORCE_17[6] + (w * (SPLIT_FORCE_17[8] + (w * (SPLIT_FORCE_17[10] + (w * (SPLIT_FORCE_17[12] + (w * (SPLIT_FORCE_17[14] + (w * SPLIT_FORCE_17[16])))))))))))))))) + (z * (SPLIT_FORCE_17[1] + (w * (SPLIT_FORCE_17[3] + (w * (SPLIT_FORCE_17[5] + (w * (SPLIT_FORCE_17[7] + (w * (SPLIT_FORCE_17[9] + (w * (SPLIT_FORCE_17[11] + (w * (SPLIT_FORCE_17[13] + (w * (SPLIT_FORCE_17[15] + (w * SPLIT_FORCE_17[17])))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_19[0] + (w * (SPLIT_MOMENT_19[2] + (w * (SPLIT_MOMENT_19[4] + (w * (SPLIT_MOMENT_19[6] + (w * (SPLIT_MOMENT_19[8] + (w * (SPLIT_MOMENT_19[10] + (w * (SPLIT_MOMENT_19[12] + (w * (SPLIT_MOMENT_19[14] + (w * (SPLIT_MOMENT_19[16] + (w * SPLIT_MOMENT_19[18])))))))))))))))))) + (z * (SPLIT_MOMENT_19[1] + (w * (SPLIT_MOMENT_19[3] + (w * (SPLIT_MOMENT_19[5] + (w * (SPLIT_MOMENT_19[7] + (w * (SPLIT_MOMENT_19[9] + (w * (SPLIT_MOMENT_19[11] + (w * (SPLIT_MOMENT_19[13] + (w * (SPLIT_MOMENT_19[15] + (w * (SPLIT_MOMENT_19[17] + (w * SPLIT_MOMENT_19[19])))))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_17_19_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_17[0] + (w * (SPLIT_FORCE_17[2] + (w * (SPLIT_FORCE_17[4] + (w * (SPLIT_FORCE_17[6] + (w * (SPLIT_FORCE_17[8] + (w * (SPLIT_FORCE_17[10] + (w * (SPLIT_FORCE_17[12] + (w * (SPLIT_FORCE_17[14] + (w * SPLIT_FORCE_17[16])))))))))))))))) + (z * (SPLIT_FORCE_17[1] + (w * (SPLIT_FORCE_17[3] + (w * (SPLIT_FORCE_17[5] + (w * (SPLIT_FORCE_17[7] + (w * (SPLIT_FORCE_17[9] + (w * (SPLIT_FORCE_17[11] + (w * (SPLIT_FORCE_17[13] + (w * (SPLIT_FORCE_17[15] + (w * SPLIT_FORCE_17[17])))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_19[0] + (w * (SPLIT_MOMENT_19[2] + (w * (SPLIT_MOMENT_19[4] + (w * (SPLIT_MOMENT_19[6] + (w * (SPLIT_MOMENT_19[8] + (w * (SPLIT_MOMENT_19[10] + (w * (SPLIT_MOMENT_19[12] + (w * (SPLIT_MOMENT_19[14] + (w * (SPLIT_MOMENT_19[16] + (w * SPLIT_MOMENT_19[18])))))))))))))))))) + (z * (SPLIT_MOMENT_19[1] + (w * (SPLIT_MOMENT_19[3] + (w * (SPLIT_MOMENT_19[5] + (w * (SPLIT_MOMENT_19[7] + (w * (SPLIT_MOMENT_19[9] + (w * (SPLIT_MOMENT_19[11] + (w * (SPLIT_MOMENT_19[13] + (w * (SPLIT_MOMENT_19[15] + (w * (SPLIT_MOMENT_19[17] + (w * SPLIT_MOMENT_19[19])))))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_17_18_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_17[0] + (w * (SPLIT_FORCE_17[2] + (w * (SPLIT_FORCE_17[4] + (w * (SPLIT_FORCE_17[6] + (w * (SPLIT_FORCE_17[8] + (w * (SPLIT_FORCE_17[10] + (w * (SPLIT_FORCE_17[12] + (w * (SPLIT_FORCE_17[14] + (w * SPLIT_FORCE_17[16])))))))))))))))) + (z * (SPLIT_FORCE_17[1] + (w * (SPLIT_FORCE_17[3] + (w * (SPLIT_FORCE_17[5] + (w * (SPLIT_FORCE_17[7] + (w * (SPLIT_FORCE_17[9] + (w * (SPLIT_FORCE_17[11] + (w * (SPLIT_FORCE_17[13] + (w * (SPLIT_FORCE_17[15] + (w * SPLIT_FORCE_17[17])))))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_18[0] + (w * (SPLIT_MOMENT_18[2] + (w * (SPLIT_MOMENT_18[4] + (w * (SPLIT_MOMENT_18[6] + (w * (SPLIT_MOMENT_18[8] + (w * (SPLIT_MOMENT_18[10] + (w * (SPLIT_MOMENT_18[12] + (w * (SPLIT_MOMENT_18[14] + (w * (SPLIT_MOMENT_18[16] + (w * SPLIT_MOMENT_18[18])))))))))))))))))) + (z * (SPLIT_MOMENT_18[1] + (w * (SPLIT_MOMENT_18[3] + (w * (SPLIT_MOMENT_18[5] + (w * (SPLIT_MOMENT_18[7] + (w * (SPLIT_MOMENT_18[9] + (w * (SPLIT_MOMENT_18[11] + (w * (SPLIT_MOMENT_18[13] + (w * (SPLIT_MOMENT_18[15] + (w * SPLIT_MOMENT_18[17])))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_17_18_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_17[0] + (w * (SPLIT_FORCE_17[2] + (w * (SPLIT_FORCE_17[4] + (w * (SPLIT_FORCE_17[6] + (w * (SPLIT_FORCE_17[8] + (w * (SPLIT_FORCE_17[10] + (w * (SPLIT_FORCE_17[12] + (w * (SPLIT_FORCE_17[14] + (w * SPLIT_FORCE_17[16])))))))))))))))) + (z * (SPLIT_FORCE_17[1] + (w * (SPLIT_FORCE_17[3] + (w * (SPLIT_FORCE_17[5] + (w * (SPLIT_FORCE_17[7] + (w * (SPLIT_FORCE_17[9] + (w * (SPLIT_FORCE_17[11] + (w * (SPLIT_FORCE_17[13] + (w * (SPLIT_FORCE_17[15] + (w * SPLIT_FORCE_17[17])))))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_18[0] + (w * (SPLIT_MOMENT_18[2] + (w * (SPLIT_MOMENT_18[4] + (w * (SPLIT_MOMENT_18[6] + (w * (SPLIT_MOMENT_18[8] + (w * (SPLIT_MOMENT_18[10] + (w * (SPLIT_MOMENT_18[12] + (w * (SPLIT_MOMENT_18[14] + (w * (SPLIT_MOMENT_18[16] + (w * SPLIT_MOMENT_18[18])))))))))))))))))) + (z * (SPLIT_MOMENT_18[1] + (w * (SPLIT_MOMENT_18[3] + (w * (SPLIT_MOMENT_18[5] + (w * (SPLIT_MOMENT_18[7] + (w * (SPLIT_MOMENT_18[9] + (w * (SPLIT_MOMENT_18[11] + (w * (SPLIT_MOMENT_18[13] + (w * (SPLIT_MOMENT_18[15] + (w * SPLIT_MOMENT_18[17])))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_16_18_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_16[0] + (w * (SPLIT_FORCE_16[2] + (w * (SPLIT_FORCE_16[4] + (w * (SPLIT_FORCE_16[6] + (w * (SPLIT_FORCE_16[8] + (w * (SPLIT_FORCE_16[10] + (w * (SPLIT_FORCE_16[12] + (w * (SPLIT_FORCE_16[14] + (w * SPLIT_FORCE_16[16])))))))))))))))) + (z * (SPLIT_FORCE_16[1] + (w * (SPLIT_FORCE_16[3] + (w * (SPLIT_FORCE_16[5] + (w * (SPLIT_FORCE_16[7] + (w * (SPLIT_FORCE_16[9] + (w * (SPLIT_FORCE_16[11] + (w * (SPLIT_FORCE_16[13] + (w * SPLIT_FORCE_16[15])))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_18[0] + (w * (SPLIT_MOMENT_18[2] + (w * (SPLIT_MOMENT_18[4] + (w * (SPLIT_MOMENT_18[6] + (w * (SPLIT_MOMENT_18[8] + (w * (SPLIT_MOMENT_18[10] + (w * (SPLIT_MOMENT_18[12] + (w * (SPLIT_MOMENT_18[14] + (w * (SPLIT_MOMENT_18[16] + (w * SPLIT_MOMENT_18[18])))))))))))))))))) + (z * (SPLIT_MOMENT_18[1] + (w * (SPLIT_MOMENT_18[3] + (w * (SPLIT_MOMENT_18[5] + (w * (SPLIT_MOMENT_18[7] + (w * (SPLIT_MOMENT_18[9] + (w * (SPLIT_MOMENT_18[11] + (w * (SPLIT_MOMENT_18[13] + (w * (SPLIT_MOMENT_18[15] + (w * SPLIT_MOMENT_18[17])))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_16_18_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_16[0] + (w * (SPLIT_FORCE_16[2] + (w * (SPLIT_FORCE_16[4] + (w * (SPLIT_FORCE_16[6] + (w * (SPLIT_FORCE_16[8] + (w * (SPLIT_FORCE_16[10] + (w * (SPLIT_FORCE_16[12] + (w * (SPLIT_FORCE_16[14] + (w * SPLIT_FORCE_16[16])))))))))))))))) + (z * (SPLIT_FORCE_16[1] + (w * (SPLIT_FORCE_16[3] + (w * (SPLIT_FORCE_16[5] + (w * (SPLIT_FORCE_16[7] + (w * (SPLIT_FORCE_16[9] + (w * (SPLIT_FORCE_16[11] + (w * (SPLIT_FORCE_16[13] + (w * SPLIT_FORCE_16[15])))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_18[0] + (w * (SPLIT_MOMENT_18[2] + (w * (SPLIT_MOMENT_18[4] + (w * (SPLIT_MOMENT_18[6] + (w * (SPLIT_MOMENT_18[8] + (w * (SPLIT_MOMENT_18[10] + (w * (SPLIT_MOMENT_18[12] + (w * (SPLIT_MOMENT_18[14] + (w * (SPLIT_MOMENT_18[16] + (w * SPLIT_MOMENT_18[18])))))))))))))))))) + (z * (SPLIT_MOMENT_18[1] + (w * (SPLIT_MOMENT_18[3] + (w * (SPLIT_MOMENT_18[5] + (w * (SPLIT_MOMENT_18[7] + (w * (SPLIT_MOMENT_18[9] + (w * (SPLIT_MOMENT_18[11] + (w * (SPLIT_MOMENT_18[13] + (w * (SPLIT_MOMENT_18[15] + (w * SPLIT_MOMENT_18[17])))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_16_17_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_16[0] + (w * (SPLIT_FORCE_16[2] + (w * (SPLIT_FORCE_16[4] + (w * (SPLIT_FORCE_16[6] + (w * (SPLIT_FORCE_16[8] + (w * (SPLIT_FORCE_16[10] + (w * (SPLIT_FORCE_16[12] + (w * (SPLIT_FORCE_16[14] + (w * SPLIT_FORCE_16[16])))))))))))))))) + (z * (SPLIT_FORCE_16[1] + (w * (SPLIT_FORCE_16[3] + (w * (SPLIT_FORCE_16[5] + (w * (SPLIT_FORCE_16[7] + (w * (SPLIT_FORCE_16[9] + (w * (SPLIT_FORCE_16[11] + (w * (SPLIT_FORCE_16[13] + (w * SPLIT_FORCE_16[15])))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_17[0] + (w * (SPLIT_MOMENT_17[2] + (w * (SPLIT_MOMENT_17[4] + (w * (SPLIT_MOMENT_17[6] + (w * (SPLIT_MOMENT_17[8] + (w * (SPLIT_MOMENT_17[10] + (w * (SPLIT_MOMENT_17[12] + (w * (SPLIT_MOMENT_17[14] + (w * SPLIT_MOMENT_17[16])))))))))))))))) + (z * (SPLIT_MOMENT_17[1] + (w * (SPLIT_MOMENT_17[3] + (w * (SPLIT_MOMENT_17[5] + (w * (SPLIT_MOMENT_17[7] + (w * (SPLIT_MOMENT_17[9] + (w * (SPLIT_MOMENT_17[11] + (w * (SPLIT_MOMENT_17[13] + (w * (SPLIT_MOMENT_17[15] + (w * SPLIT_MOMENT_17[17])))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_16_17_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_16[0] + (w * (SPLIT_FORCE_16[2] + (w * (SPLIT_FORCE_16[4] + (w * (SPLIT_FORCE_16[6] + (w * (SPLIT_FORCE_16[8] + (w * (SPLIT_FORCE_16[10] + (w * (SPLIT_FORCE_16[12] + (w * (SPLIT_FORCE_16[14] + (w * SPLIT_FORCE_16[16])))))))))))))))) + (z * (SPLIT_FORCE_16[1] + (w * (SPLIT_FORCE_16[3] + (w * (SPLIT_FORCE_16[5] + (w * (SPLIT_FORCE_16[7] + (w * (SPLIT_FORCE_16[9] + (w * (SPLIT_FORCE_16[11] + (w * (SPLIT_FORCE_16[13] + (w * SPLIT_FORCE_16[15])))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_17[0] + (w * (SPLIT_MOMENT_17[2] + (w * (SPLIT_MOMENT_17[4] + (w * (SPLIT_MOMENT_17[6] + (w * (SPLIT_MOMENT_17[8] + (w * (SPLIT_MOMENT_17[10] + (w * (SPLIT_MOMENT_17[12] + (w * (SPLIT_MOMENT_17[14] + (w * SPLIT_MOMENT_17[16])))))))))))))))) + (z * (SPLIT_MOMENT_17[1] + (w * (SPLIT_MOMENT_17[3] + (w * (SPLIT_MOMENT_17[5] + (w * (SPLIT_MOMENT_17[7] + (w * (SPLIT_MOMENT_17[9] + (w * (SPLIT_MOMENT_17[11] + (w * (SPLIT_MOMENT_17[13] + (w * (SPLIT_MOMENT_17[15] + (w * SPLIT_MOMENT_17[17])))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_15_17_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_15[0] + (w * (SPLIT_FORCE_15[2] + (w * (SPLIT_FORCE_15[4] + (w * (SPLIT_FORCE_15[6] + (w * (SPLIT_FORCE_15[8] + (w * (SPLIT_FORCE_15[10] + (w * (SPLIT_FORCE_15[12] + (w * SPLIT_FORCE_15[14])))))))))))))) + (z * (SPLIT_FORCE_15[1] + (w * (SPLIT_FORCE_15[3] + (w * (SPLIT_FORCE_15[5] + (w * (SPLIT_FORCE_15[7] + (w * (SPLIT_FORCE_15[9] + (w * (SPLIT_FORCE_15[11] + (w * (SPLIT_FORCE_15[13] + (w * SPLIT_FORCE_15[15])))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_17[0] + (w * (SPLIT_MOMENT_17[2] + (w * (SPLIT_MOMENT_17[4] + (w * (SPLIT_MOMENT_17[6] + (w * (SPLIT_MOMENT_17[8] + (w * (SPLIT_MOMENT_17[10] + (w * (SPLIT_MOMENT_17[12] + (w * (SPLIT_MOMENT_17[14] + (w * SPLIT_MOMENT_17[16])))))))))))))))) + (z * (SPLIT_MOMENT_17[1] + (w * (SPLIT_MOMENT_17[3] + (w * (SPLIT_MOMENT_17[5] + (w * (SPLIT_MOMENT_17[7] + (w * (SPLIT_MOMENT_17[9] + (w * (SPLIT_MOMENT_17[11] + (w * (SPLIT_MOMENT_17[13] + (w * (SPLIT_MOMENT_17[15] + (w * SPLIT_MOMENT_17[17])))))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_15_17_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_15[0] + (w * (SPLIT_FORCE_15[2] + (w * (SPLIT_FORCE_15[4] + (w * (SPLIT_FORCE_15[6] + (w * (SPLIT_FORCE_15[8] + (w * (SPLIT_FORCE_15[10] + (w * (SPLIT_FORCE_15[12] + (w * SPLIT_FORCE_15[14])))))))))))))) + (z * (SPLIT_FORCE_15[1] + (w * (SPLIT_FORCE_15[3] + (w * (SPLIT_FORCE_15[5] + (w * (SPLIT_FORCE_15[7] + (w * (SPLIT_FORCE_15[9] + (w * (SPLIT_FORCE_15[11] + (w * (SPLIT_FORCE_15[13] + (w * SPLIT_FORCE_15[15])))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_17[0] + (w * (SPLIT_MOMENT_17[2] + (w * (SPLIT_MOMENT_17[4] + (w * (SPLIT_MOMENT_17[6] + (w * (SPLIT_MOMENT_17[8] + (w * (SPLIT_MOMENT_17[10] + (w * (SPLIT_MOMENT_17[12] + (w * (SPLIT_MOMENT_17[14] + (w * SPLIT_MOMENT_17[16])))))))))))))))) + (z * (SPLIT_MOMENT_17[1] + (w * (SPLIT_MOMENT_17[3] + (w * (SPLIT_MOMENT_17[5] + (w * (SPLIT_MOMENT_17[7] + (w * (SPLIT_MOMENT_17[9] + (w * (SPLIT_MOMENT_17[11] + (w * (SPLIT_MOMENT_17[13] + (w * (SPLIT_MOMENT_17[15] + (w * SPLIT_MOMENT_17[17])))))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_15_16_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_15[0] + (w * (SPLIT_FORCE_15[2] + (w * (SPLIT_FORCE_15[4] + (w * (SPLIT_FORCE_15[6] + (w * (SPLIT_FORCE_15[8] + (w * (SPLIT_FORCE_15[10] + (w * (SPLIT_FORCE_15[12] + (w * SPLIT_FORCE_15[14])))))))))))))) + (z * (SPLIT_FORCE_15[1] + (w * (SPLIT_FORCE_15[3] + (w * (SPLIT_FORCE_15[5] + (w * (SPLIT_FORCE_15[7] + (w * (SPLIT_FORCE_15[9] + (w * (SPLIT_FORCE_15[11] + (w * (SPLIT_FORCE_15[13] + (w * SPLIT_FORCE_15[15])))))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_16[0] + (w * (SPLIT_MOMENT_16[2] + (w * (SPLIT_MOMENT_16[4] + (w * (SPLIT_MOMENT_16[6] + (w * (SPLIT_MOMENT_16[8] + (w * (SPLIT_MOMENT_16[10] + (w * (SPLIT_MOMENT_16[12] + (w * (SPLIT_MOMENT_16[14] + (w * SPLIT_MOMENT_16[16])))))))))))))))) + (z * (SPLIT_MOMENT_16[1] + (w * (SPLIT_MOMENT_16[3] + (w * (SPLIT_MOMENT_16[5] + (w * (SPLIT_MOMENT_16[7] + (w * (SPLIT_MOMENT_16[9] + (w * (SPLIT_MOMENT_16[11] + (w * (SPLIT_MOMENT_16[13] + (w * SPLIT_MOMENT_16[15])))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_15_16_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_15[0] + (w * (SPLIT_FORCE_15[2] + (w * (SPLIT_FORCE_15[4] + (w * (SPLIT_FORCE_15[6] + (w * (SPLIT_FORCE_15[8] + (w * (SPLIT_FORCE_15[10] + (w * (SPLIT_FORCE_15[12] + (w * SPLIT_FORCE_15[14])))))))))))))) + (z * (SPLIT_FORCE_15[1] + (w * (SPLIT_FORCE_15[3] + (w * (SPLIT_FORCE_15[5] + (w * (SPLIT_FORCE_15[7] + (w * (SPLIT_FORCE_15[9] + (w * (SPLIT_FORCE_15[11] + (w * (SPLIT_FORCE_15[13] + (w * SPLIT_FORCE_15[15])))))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_16[0] + (w * (SPLIT_MOMENT_16[2] + (w * (SPLIT_MOMENT_16[4] + (w * (SPLIT_MOMENT_16[6] + (w * (SPLIT_MOMENT_16[8] + (w * (SPLIT_MOMENT_16[10] + (w * (SPLIT_MOMENT_16[12] + (w * (SPLIT_MOMENT_16[14] + (w * SPLIT_MOMENT_16[16])))))))))))))))) + (z * (SPLIT_MOMENT_16[1] + (w * (SPLIT_MOMENT_16[3] + (w * (SPLIT_MOMENT_16[5] + (w * (SPLIT_MOMENT_16[7] + (w * (SPLIT_MOMENT_16[9] + (w * (SPLIT_MOMENT_16[11] + (w * (SPLIT_MOMENT_16[13] + (w * SPLIT_MOMENT_16[15])))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_14_16_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_14[0] + (w * (SPLIT_FORCE_14[2] + (w * (SPLIT_FORCE_14[4] + (w * (SPLIT_FORCE_14[6] + (w * (SPLIT_FORCE_14[8] + (w * (SPLIT_FORCE_14[10] + (w * (SPLIT_FORCE_14[12] + (w * SPLIT_FORCE_14[14])))))))))))))) + (z * (SPLIT_FORCE_14[1] + (w * (SPLIT_FORCE_14[3] + (w * (SPLIT_FORCE_14[5] + (w * (SPLIT_FORCE_14[7] + (w * (SPLIT_FORCE_14[9] + (w * (SPLIT_FORCE_14[11] + (w * SPLIT_FORCE_14[13])))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_16[0] + (w * (SPLIT_MOMENT_16[2] + (w * (SPLIT_MOMENT_16[4] + (w * (SPLIT_MOMENT_16[6] + (w * (SPLIT_MOMENT_16[8] + (w * (SPLIT_MOMENT_16[10] + (w * (SPLIT_MOMENT_16[12] + (w * (SPLIT_MOMENT_16[14] + (w * SPLIT_MOMENT_16[16])))))))))))))))) + (z * (SPLIT_MOMENT_16[1] + (w * (SPLIT_MOMENT_16[3] + (w * (SPLIT_MOMENT_16[5] + (w * (SPLIT_MOMENT_16[7] + (w * (SPLIT_MOMENT_16[9] + (w * (SPLIT_MOMENT_16[11] + (w * (SPLIT_MOMENT_16[13] + (w * SPLIT_MOMENT_16[15])))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_14_16_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_14[0] + (w * (SPLIT_FORCE_14[2] + (w * (SPLIT_FORCE_14[4] + (w * (SPLIT_FORCE_14[6] + (w * (SPLIT_FORCE_14[8] + (w * (SPLIT_FORCE_14[10] + (w * (SPLIT_FORCE_14[12] + (w * SPLIT_FORCE_14[14])))))))))))))) + (z * (SPLIT_FORCE_14[1] + (w * (SPLIT_FORCE_14[3] + (w * (SPLIT_FORCE_14[5] + (w * (SPLIT_FORCE_14[7] + (w * (SPLIT_FORCE_14[9] + (w * (SPLIT_FORCE_14[11] + (w * SPLIT_FORCE_14[13])))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_16[0] + (w * (SPLIT_MOMENT_16[2] + (w * (SPLIT_MOMENT_16[4] + (w * (SPLIT_MOMENT_16[6] + (w * (SPLIT_MOMENT_16[8] + (w * (SPLIT_MOMENT_16[10] + (w * (SPLIT_MOMENT_16[12] + (w * (SPLIT_MOMENT_16[14] + (w * SPLIT_MOMENT_16[16])))))))))))))))) + (z * (SPLIT_MOMENT_16[1] + (w * (SPLIT_MOMENT_16[3] + (w * (SPLIT_MOMENT_16[5] + (w * (SPLIT_MOMENT_16[7] + (w * (SPLIT_MOMENT_16[9] + (w * (SPLIT_MOMENT_16[11] + (w * (SPLIT_MOMENT_16[13] + (w * SPLIT_MOMENT_16[15])))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_14_15_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_14[0] + (w * (SPLIT_FORCE_14[2] + (w * (SPLIT_FORCE_14[4] + (w * (SPLIT_FORCE_14[6] + (w * (SPLIT_FORCE_14[8] + (w * (SPLIT_FORCE_14[10] + (w * (SPLIT_FORCE_14[12] + (w * SPLIT_FORCE_14[14])))))))))))))) + (z * (SPLIT_FORCE_14[1] + (w * (SPLIT_FORCE_14[3] + (w * (SPLIT_FORCE_14[5] + (w * (SPLIT_FORCE_14[7] + (w * (SPLIT_FORCE_14[9] + (w * (SPLIT_FORCE_14[11] + (w * SPLIT_FORCE_14[13])))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_15[0] + (w * (SPLIT_MOMENT_15[2] + (w * (SPLIT_MOMENT_15[4] + (w * (SPLIT_MOMENT_15[6] + (w * (SPLIT_MOMENT_15[8] + (w * (SPLIT_MOMENT_15[10] + (w * (SPLIT_MOMENT_15[12] + (w * SPLIT_MOMENT_15[14])))))))))))))) + (z * (SPLIT_MOMENT_15[1] + (w * (SPLIT_MOMENT_15[3] + (w * (SPLIT_MOMENT_15[5] + (w * (SPLIT_MOMENT_15[7] + (w * (SPLIT_MOMENT_15[9] + (w * (SPLIT_MOMENT_15[11] + (w * (SPLIT_MOMENT_15[13] + (w * SPLIT_MOMENT_15[15])))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_14_15_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_14[0] + (w * (SPLIT_FORCE_14[2] + (w * (SPLIT_FORCE_14[4] + (w * (SPLIT_FORCE_14[6] + (w * (SPLIT_FORCE_14[8] + (w * (SPLIT_FORCE_14[10] + (w * (SPLIT_FORCE_14[12] + (w * SPLIT_FORCE_14[14])))))))))))))) + (z * (SPLIT_FORCE_14[1] + (w * (SPLIT_FORCE_14[3] + (w * (SPLIT_FORCE_14[5] + (w * (SPLIT_FORCE_14[7] + (w * (SPLIT_FORCE_14[9] + (w * (SPLIT_FORCE_14[11] + (w * SPLIT_FORCE_14[13])))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_15[0] + (w * (SPLIT_MOMENT_15[2] + (w * (SPLIT_MOMENT_15[4] + (w * (SPLIT_MOMENT_15[6] + (w * (SPLIT_MOMENT_15[8] + (w * (SPLIT_MOMENT_15[10] + (w * (SPLIT_MOMENT_15[12] + (w * SPLIT_MOMENT_15[14])))))))))))))) + (z * (SPLIT_MOMENT_15[1] + (w * (SPLIT_MOMENT_15[3] + (w * (SPLIT_MOMENT_15[5] + (w * (SPLIT_MOMENT_15[7] + (w * (SPLIT_MOMENT_15[9] + (w * (SPLIT_MOMENT_15[11] + (w * (SPLIT_MOMENT_15[13] + (w * SPLIT_MOMENT_15[15])))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_13_15_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_13[0] + (w * (SPLIT_FORCE_13[2] + (w * (SPLIT_FORCE_13[4] + (w * (SPLIT_FORCE_13[6] + (w * (SPLIT_FORCE_13[8] + (w * (SPLIT_FORCE_13[10] + (w * SPLIT_FORCE_13[12])))))))))))) + (z * (SPLIT_FORCE_13[1] + (w * (SPLIT_FORCE_13[3] + (w * (SPLIT_FORCE_13[5] + (w * (SPLIT_FORCE_13[7] + (w * (SPLIT_FORCE_13[9] + (w * (SPLIT_FORCE_13[11] + (w * SPLIT_FORCE_13[13])))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_15[0] + (w * (SPLIT_MOMENT_15[2] + (w * (SPLIT_MOMENT_15[4] + (w * (SPLIT_MOMENT_15[6] + (w * (SPLIT_MOMENT_15[8] + (w * (SPLIT_MOMENT_15[10] + (w * (SPLIT_MOMENT_15[12] + (w * SPLIT_MOMENT_15[14])))))))))))))) + (z * (SPLIT_MOMENT_15[1] + (w * (SPLIT_MOMENT_15[3] + (w * (SPLIT_MOMENT_15[5] + (w * (SPLIT_MOMENT_15[7] + (w * (SPLIT_MOMENT_15[9] + (w * (SPLIT_MOMENT_15[11] + (w * (SPLIT_MOMENT_15[13] + (w * SPLIT_MOMENT_15[15])))))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_13_15_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_13[0] + (w * (SPLIT_FORCE_13[2] + (w * (SPLIT_FORCE_13[4] + (w * (SPLIT_FORCE_13[6] + (w * (SPLIT_FORCE_13[8] + (w * (SPLIT_FORCE_13[10] + (w * SPLIT_FORCE_13[12])))))))))))) + (z * (SPLIT_FORCE_13[1] + (w * (SPLIT_FORCE_13[3] + (w * (SPLIT_FORCE_13[5] + (w * (SPLIT_FORCE_13[7] + (w * (SPLIT_FORCE_13[9] + (w * (SPLIT_FORCE_13[11] + (w * SPLIT_FORCE_13[13])))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_15[0] + (w * (SPLIT_MOMENT_15[2] + (w * (SPLIT_MOMENT_15[4] + (w * (SPLIT_MOMENT_15[6] + (w * (SPLIT_MOMENT_15[8] + (w * (SPLIT_MOMENT_15[10] + (w * (SPLIT_MOMENT_15[12] + (w * SPLIT_MOMENT_15[14])))))))))))))) + (z * (SPLIT_MOMENT_15[1] + (w * (SPLIT_MOMENT_15[3] + (w * (SPLIT_MOMENT_15[5] + (w * (SPLIT_MOMENT_15[7] + (w * (SPLIT_MOMENT_15[9] + (w * (SPLIT_MOMENT_15[11] + (w * (SPLIT_MOMENT_15[13] + (w * SPLIT_MOMENT_15[15])))))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_13_14_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_13[0] + (w * (SPLIT_FORCE_13[2] + (w * (SPLIT_FORCE_13[4] + (w * (SPLIT_FORCE_13[6] + (w * (SPLIT_FORCE_13[8] + (w * (SPLIT_FORCE_13[10] + (w * SPLIT_FORCE_13[12])))))))))))) + (z * (SPLIT_FORCE_13[1] + (w * (SPLIT_FORCE_13[3] + (w * (SPLIT_FORCE_13[5] + (w * (SPLIT_FORCE_13[7] + (w * (SPLIT_FORCE_13[9] + (w * (SPLIT_FORCE_13[11] + (w * SPLIT_FORCE_13[13])))))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_14[0] + (w * (SPLIT_MOMENT_14[2] + (w * (SPLIT_MOMENT_14[4] + (w * (SPLIT_MOMENT_14[6] + (w * (SPLIT_MOMENT_14[8] + (w * (SPLIT_MOMENT_14[10] + (w * (SPLIT_MOMENT_14[12] + (w * SPLIT_MOMENT_14[14])))))))))))))) + (z * (SPLIT_MOMENT_14[1] + (w * (SPLIT_MOMENT_14[3] + (w * (SPLIT_MOMENT_14[5] + (w * (SPLIT_MOMENT_14[7] + (w * (SPLIT_MOMENT_14[9] + (w * (SPLIT_MOMENT_14[11] + (w * SPLIT_MOMENT_14[13])))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_13_14_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_13[0] + (w * (SPLIT_FORCE_13[2] + (w * (SPLIT_FORCE_13[4] + (w * (SPLIT_FORCE_13[6] + (w * (SPLIT_FORCE_13[8] + (w * (SPLIT_FORCE_13[10] + (w * SPLIT_FORCE_13[12])))))))))))) + (z * (SPLIT_FORCE_13[1] + (w * (SPLIT_FORCE_13[3] + (w * (SPLIT_FORCE_13[5] + (w * (SPLIT_FORCE_13[7] + (w * (SPLIT_FORCE_13[9] + (w * (SPLIT_FORCE_13[11] + (w * SPLIT_FORCE_13[13])))))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_14[0] + (w * (SPLIT_MOMENT_14[2] + (w * (SPLIT_MOMENT_14[4] + (w * (SPLIT_MOMENT_14[6] + (w * (SPLIT_MOMENT_14[8] + (w * (SPLIT_MOMENT_14[10] + (w * (SPLIT_MOMENT_14[12] + (w * SPLIT_MOMENT_14[14])))))))))))))) + (z * (SPLIT_MOMENT_14[1] + (w * (SPLIT_MOMENT_14[3] + (w * (SPLIT_MOMENT_14[5] + (w * (SPLIT_MOMENT_14[7] + (w * (SPLIT_MOMENT_14[9] + (w * (SPLIT_MOMENT_14[11] + (w * SPLIT_MOMENT_14[13])))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_12_14_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_12[0] + (w * (SPLIT_FORCE_12[2] + (w * (SPLIT_FORCE_12[4] + (w * (SPLIT_FORCE_12[6] + (w * (SPLIT_FORCE_12[8] + (w * (SPLIT_FORCE_12[10] + (w * SPLIT_FORCE_12[12])))))))))))) + (z * (SPLIT_FORCE_12[1] + (w * (SPLIT_FORCE_12[3] + (w * (SPLIT_FORCE_12[5] + (w * (SPLIT_FORCE_12[7] + (w * (SPLIT_FORCE_12[9] + (w * SPLIT_FORCE_12[11])))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_14[0] + (w * (SPLIT_MOMENT_14[2] + (w * (SPLIT_MOMENT_14[4] + (w * (SPLIT_MOMENT_14[6] + (w * (SPLIT_MOMENT_14[8] + (w * (SPLIT_MOMENT_14[10] + (w * (SPLIT_MOMENT_14[12] + (w * SPLIT_MOMENT_14[14])))))))))))))) + (z * (SPLIT_MOMENT_14[1] + (w * (SPLIT_MOMENT_14[3] + (w * (SPLIT_MOMENT_14[5] + (w * (SPLIT_MOMENT_14[7] + (w * (SPLIT_MOMENT_14[9] + (w * (SPLIT_MOMENT_14[11] + (w * SPLIT_MOMENT_14[13])))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_12_14_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_12[0] + (w * (SPLIT_FORCE_12[2] + (w * (SPLIT_FORCE_12[4] + (w * (SPLIT_FORCE_12[6] + (w * (SPLIT_FORCE_12[8] + (w * (SPLIT_FORCE_12[10] + (w * SPLIT_FORCE_12[12])))))))))))) + (z * (SPLIT_FORCE_12[1] + (w * (SPLIT_FORCE_12[3] + (w * (SPLIT_FORCE_12[5] + (w * (SPLIT_FORCE_12[7] + (w * (SPLIT_FORCE_12[9] + (w * SPLIT_FORCE_12[11])))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_14[0] + (w * (SPLIT_MOMENT_14[2] + (w * (SPLIT_MOMENT_14[4] + (w * (SPLIT_MOMENT_14[6] + (w * (SPLIT_MOMENT_14[8] + (w * (SPLIT_MOMENT_14[10] + (w * (SPLIT_MOMENT_14[12] + (w * SPLIT_MOMENT_14[14])))))))))))))) + (z * (SPLIT_MOMENT_14[1] + (w * (SPLIT_MOMENT_14[3] + (w * (SPLIT_MOMENT_14[5] + (w * (SPLIT_MOMENT_14[7] + (w * (SPLIT_MOMENT_14[9] + (w * (SPLIT_MOMENT_14[11] + (w * SPLIT_MOMENT_14[13])))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_12_13_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_12[0] + (w * (SPLIT_FORCE_12[2] + (w * (SPLIT_FORCE_12[4] + (w * (SPLIT_FORCE_12[6] + (w * (SPLIT_FORCE_12[8] + (w * (SPLIT_FORCE_12[10] + (w * SPLIT_FORCE_12[12])))))))))))) + (z * (SPLIT_FORCE_12[1] + (w * (SPLIT_FORCE_12[3] + (w * (SPLIT_FORCE_12[5] + (w * (SPLIT_FORCE_12[7] + (w * (SPLIT_FORCE_12[9] + (w * SPLIT_FORCE_12[11])))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_13[0] + (w * (SPLIT_MOMENT_13[2] + (w * (SPLIT_MOMENT_13[4] + (w * (SPLIT_MOMENT_13[6] + (w * (SPLIT_MOMENT_13[8] + (w * (SPLIT_MOMENT_13[10] + (w * SPLIT_MOMENT_13[12])))))))))))) + (z * (SPLIT_MOMENT_13[1] + (w * (SPLIT_MOMENT_13[3] + (w * (SPLIT_MOMENT_13[5] + (w * (SPLIT_MOMENT_13[7] + (w * (SPLIT_MOMENT_13[9] + (w * (SPLIT_MOMENT_13[11] + (w * SPLIT_MOMENT_13[13])))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_12_13_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_12[0] + (w * (SPLIT_FORCE_12[2] + (w * (SPLIT_FORCE_12[4] + (w * (SPLIT_FORCE_12[6] + (w * (SPLIT_FORCE_12[8] + (w * (SPLIT_FORCE_12[10] + (w * SPLIT_FORCE_12[12])))))))))))) + (z * (SPLIT_FORCE_12[1] + (w * (SPLIT_FORCE_12[3] + (w * (SPLIT_FORCE_12[5] + (w * (SPLIT_FORCE_12[7] + (w * (SPLIT_FORCE_12[9] + (w * SPLIT_FORCE_12[11])))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_13[0] + (w * (SPLIT_MOMENT_13[2] + (w * (SPLIT_MOMENT_13[4] + (w * (SPLIT_MOMENT_13[6] + (w * (SPLIT_MOMENT_13[8] + (w * (SPLIT_MOMENT_13[10] + (w * SPLIT_MOMENT_13[12])))))))))))) + (z * (SPLIT_MOMENT_13[1] + (w * (SPLIT_MOMENT_13[3] + (w * (SPLIT_MOMENT_13[5] + (w * (SPLIT_MOMENT_13[7] + (w * (SPLIT_MOMENT_13[9] + (w * (SPLIT_MOMENT_13[11] + (w * SPLIT_MOMENT_13[13])))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_11_13_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_11[0] + (w * (SPLIT_FORCE_11[2] + (w * (SPLIT_FORCE_11[4] + (w * (SPLIT_FORCE_11[6] + (w * (SPLIT_FORCE_11[8] + (w * SPLIT_FORCE_11[10])))))))))) + (z * (SPLIT_FORCE_11[1] + (w * (SPLIT_FORCE_11[3] + (w * (SPLIT_FORCE_11[5] + (w * (SPLIT_FORCE_11[7] + (w * (SPLIT_FORCE_11[9] + (w * SPLIT_FORCE_11[11])))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_13[0] + (w * (SPLIT_MOMENT_13[2] + (w * (SPLIT_MOMENT_13[4] + (w * (SPLIT_MOMENT_13[6] + (w * (SPLIT_MOMENT_13[8] + (w * (SPLIT_MOMENT_13[10] + (w * SPLIT_MOMENT_13[12])))))))))))) + (z * (SPLIT_MOMENT_13[1] + (w * (SPLIT_MOMENT_13[3] + (w * (SPLIT_MOMENT_13[5] + (w * (SPLIT_MOMENT_13[7] + (w * (SPLIT_MOMENT_13[9] + (w * (SPLIT_MOMENT_13[11] + (w * SPLIT_MOMENT_13[13])))))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_11_13_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_11[0] + (w * (SPLIT_FORCE_11[2] + (w * (SPLIT_FORCE_11[4] + (w * (SPLIT_FORCE_11[6] + (w * (SPLIT_FORCE_11[8] + (w * SPLIT_FORCE_11[10])))))))))) + (z * (SPLIT_FORCE_11[1] + (w * (SPLIT_FORCE_11[3] + (w * (SPLIT_FORCE_11[5] + (w * (SPLIT_FORCE_11[7] + (w * (SPLIT_FORCE_11[9] + (w * SPLIT_FORCE_11[11])))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_13[0] + (w * (SPLIT_MOMENT_13[2] + (w * (SPLIT_MOMENT_13[4] + (w * (SPLIT_MOMENT_13[6] + (w * (SPLIT_MOMENT_13[8] + (w * (SPLIT_MOMENT_13[10] + (w * SPLIT_MOMENT_13[12])))))))))))) + (z * (SPLIT_MOMENT_13[1] + (w * (SPLIT_MOMENT_13[3] + (w * (SPLIT_MOMENT_13[5] + (w * (SPLIT_MOMENT_13[7] + (w * (SPLIT_MOMENT_13[9] + (w * (SPLIT_MOMENT_13[11] + (w * SPLIT_MOMENT_13[13])))))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_11_12_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_11[0] + (w * (SPLIT_FORCE_11[2] + (w * (SPLIT_FORCE_11[4] + (w * (SPLIT_FORCE_11[6] + (w * (SPLIT_FORCE_11[8] + (w * SPLIT_FORCE_11[10])))))))))) + (z * (SPLIT_FORCE_11[1] + (w * (SPLIT_FORCE_11[3] + (w * (SPLIT_FORCE_11[5] + (w * (SPLIT_FORCE_11[7] + (w * (SPLIT_FORCE_11[9] + (w * SPLIT_FORCE_11[11])))))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_12[0] + (w * (SPLIT_MOMENT_12[2] + (w * (SPLIT_MOMENT_12[4] + (w * (SPLIT_MOMENT_12[6] + (w * (SPLIT_MOMENT_12[8] + (w * (SPLIT_MOMENT_12[10] + (w * SPLIT_MOMENT_12[12])))))))))))) + (z * (SPLIT_MOMENT_12[1] + (w * (SPLIT_MOMENT_12[3] + (w * (SPLIT_MOMENT_12[5] + (w * (SPLIT_MOMENT_12[7] + (w * (SPLIT_MOMENT_12[9] + (w * SPLIT_MOMENT_12[11])))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_11_12_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_11[0] + (w * (SPLIT_FORCE_11[2] + (w * (SPLIT_FORCE_11[4] + (w * (SPLIT_FORCE_11[6] + (w * (SPLIT_FORCE_11[8] + (w * SPLIT_FORCE_11[10])))))))))) + (z * (SPLIT_FORCE_11[1] + (w * (SPLIT_FORCE_11[3] + (w * (SPLIT_FORCE_11[5] + (w * (SPLIT_FORCE_11[7] + (w * (SPLIT_FORCE_11[9] + (w * SPLIT_FORCE_11[11])))))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_12[0] + (w * (SPLIT_MOMENT_12[2] + (w * (SPLIT_MOMENT_12[4] + (w * (SPLIT_MOMENT_12[6] + (w * (SPLIT_MOMENT_12[8] + (w * (SPLIT_MOMENT_12[10] + (w * SPLIT_MOMENT_12[12])))))))))))) + (z * (SPLIT_MOMENT_12[1] + (w * (SPLIT_MOMENT_12[3] + (w * (SPLIT_MOMENT_12[5] + (w * (SPLIT_MOMENT_12[7] + (w * (SPLIT_MOMENT_12[9] + (w * SPLIT_MOMENT_12[11])))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_10_12_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_10[0] + (w * (SPLIT_FORCE_10[2] + (w * (SPLIT_FORCE_10[4] + (w * (SPLIT_FORCE_10[6] + (w * (SPLIT_FORCE_10[8] + (w * SPLIT_FORCE_10[10])))))))))) + (z * (SPLIT_FORCE_10[1] + (w * (SPLIT_FORCE_10[3] + (w * (SPLIT_FORCE_10[5] + (w * (SPLIT_FORCE_10[7] + (w * SPLIT_FORCE_10[9])))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_12[0] + (w * (SPLIT_MOMENT_12[2] + (w * (SPLIT_MOMENT_12[4] + (w * (SPLIT_MOMENT_12[6] + (w * (SPLIT_MOMENT_12[8] + (w * (SPLIT_MOMENT_12[10] + (w * SPLIT_MOMENT_12[12])))))))))))) + (z * (SPLIT_MOMENT_12[1] + (w * (SPLIT_MOMENT_12[3] + (w * (SPLIT_MOMENT_12[5] + (w * (SPLIT_MOMENT_12[7] + (w * (SPLIT_MOMENT_12[9] + (w * SPLIT_MOMENT_12[11])))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_10_12_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_10[0] + (w * (SPLIT_FORCE_10[2] + (w * (SPLIT_FORCE_10[4] + (w * (SPLIT_FORCE_10[6] + (w * (SPLIT_FORCE_10[8] + (w * SPLIT_FORCE_10[10])))))))))) + (z * (SPLIT_FORCE_10[1] + (w * (SPLIT_FORCE_10[3] + (w * (SPLIT_FORCE_10[5] + (w * (SPLIT_FORCE_10[7] + (w * SPLIT_FORCE_10[9])))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_12[0] + (w * (SPLIT_MOMENT_12[2] + (w * (SPLIT_MOMENT_12[4] + (w * (SPLIT_MOMENT_12[6] + (w * (SPLIT_MOMENT_12[8] + (w * (SPLIT_MOMENT_12[10] + (w * SPLIT_MOMENT_12[12])))))))))))) + (z * (SPLIT_MOMENT_12[1] + (w * (SPLIT_MOMENT_12[3] + (w * (SPLIT_MOMENT_12[5] + (w * (SPLIT_MOMENT_12[7] + (w * (SPLIT_MOMENT_12[9] + (w * SPLIT_MOMENT_12[11])))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_10_11_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_10[0] + (w * (SPLIT_FORCE_10[2] + (w * (SPLIT_FORCE_10[4] + (w * (SPLIT_FORCE_10[6] + (w * (SPLIT_FORCE_10[8] + (w * SPLIT_FORCE_10[10])))))))))) + (z * (SPLIT_FORCE_10[1] + (w * (SPLIT_FORCE_10[3] + (w * (SPLIT_FORCE_10[5] + (w * (SPLIT_FORCE_10[7] + (w * SPLIT_FORCE_10[9])))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_11[0] + (w * (SPLIT_MOMENT_11[2] + (w * (SPLIT_MOMENT_11[4] + (w * (SPLIT_MOMENT_11[6] + (w * (SPLIT_MOMENT_11[8] + (w * SPLIT_MOMENT_11[10])))))))))) + (z * (SPLIT_MOMENT_11[1] + (w * (SPLIT_MOMENT_11[3] + (w * (SPLIT_MOMENT_11[5] + (w * (SPLIT_MOMENT_11[7] + (w * (SPLIT_MOMENT_11[9] + (w * SPLIT_MOMENT_11[11])))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_10_11_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_10[0] + (w * (SPLIT_FORCE_10[2] + (w * (SPLIT_FORCE_10[4] + (w * (SPLIT_FORCE_10[6] + (w * (SPLIT_FORCE_10[8] + (w * SPLIT_FORCE_10[10])))))))))) + (z * (SPLIT_FORCE_10[1] + (w * (SPLIT_FORCE_10[3] + (w * (SPLIT_FORCE_10[5] + (w * (SPLIT_FORCE_10[7] + (w * SPLIT_FORCE_10[9])))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_11[0] + (w * (SPLIT_MOMENT_11[2] + (w * (SPLIT_MOMENT_11[4] + (w * (SPLIT_MOMENT_11[6] + (w * (SPLIT_MOMENT_11[8] + (w * SPLIT_MOMENT_11[10])))))))))) + (z * (SPLIT_MOMENT_11[1] + (w * (SPLIT_MOMENT_11[3] + (w * (SPLIT_MOMENT_11[5] + (w * (SPLIT_MOMENT_11[7] + (w * (SPLIT_MOMENT_11[9] + (w * SPLIT_MOMENT_11[11])))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_9_11_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_9[0] + (w * (SPLIT_FORCE_9[2] + (w * (SPLIT_FORCE_9[4] + (w * (SPLIT_FORCE_9[6] + (w * SPLIT_FORCE_9[8])))))))) + (z * (SPLIT_FORCE_9[1] + (w * (SPLIT_FORCE_9[3] + (w * (SPLIT_FORCE_9[5] + (w * (SPLIT_FORCE_9[7] + (w * SPLIT_FORCE_9[9])))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_11[0] + (w * (SPLIT_MOMENT_11[2] + (w * (SPLIT_MOMENT_11[4] + (w * (SPLIT_MOMENT_11[6] + (w * (SPLIT_MOMENT_11[8] + (w * SPLIT_MOMENT_11[10])))))))))) + (z * (SPLIT_MOMENT_11[1] + (w * (SPLIT_MOMENT_11[3] + (w * (SPLIT_MOMENT_11[5] + (w * (SPLIT_MOMENT_11[7] + (w * (SPLIT_MOMENT_11[9] + (w * SPLIT_MOMENT_11[11])))))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_9_11_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_9[0] + (w * (SPLIT_FORCE_9[2] + (w * (SPLIT_FORCE_9[4] + (w * (SPLIT_FORCE_9[6] + (w * SPLIT_FORCE_9[8])))))))) + (z * (SPLIT_FORCE_9[1] + (w * (SPLIT_FORCE_9[3] + (w * (SPLIT_FORCE_9[5] + (w * (SPLIT_FORCE_9[7] + (w * SPLIT_FORCE_9[9])))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_11[0] + (w * (SPLIT_MOMENT_11[2] + (w * (SPLIT_MOMENT_11[4] + (w * (SPLIT_MOMENT_11[6] + (w * (SPLIT_MOMENT_11[8] + (w * SPLIT_MOMENT_11[10])))))))))) + (z * (SPLIT_MOMENT_11[1] + (w * (SPLIT_MOMENT_11[3] + (w * (SPLIT_MOMENT_11[5] + (w * (SPLIT_MOMENT_11[7] + (w * (SPLIT_MOMENT_11[9] + (w * SPLIT_MOMENT_11[11])))))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_9_10_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_9[0] + (w * (SPLIT_FORCE_9[2] + (w * (SPLIT_FORCE_9[4] + (w * (SPLIT_FORCE_9[6] + (w * SPLIT_FORCE_9[8])))))))) + (z * (SPLIT_FORCE_9[1] + (w * (SPLIT_FORCE_9[3] + (w * (SPLIT_FORCE_9[5] + (w * (SPLIT_FORCE_9[7] + (w * SPLIT_FORCE_9[9])))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_10[0] + (w * (SPLIT_MOMENT_10[2] + (w * (SPLIT_MOMENT_10[4] + (w * (SPLIT_MOMENT_10[6] + (w * (SPLIT_MOMENT_10[8] + (w * SPLIT_MOMENT_10[10])))))))))) + (z * (SPLIT_MOMENT_10[1] + (w * (SPLIT_MOMENT_10[3] + (w * (SPLIT_MOMENT_10[5] + (w * (SPLIT_MOMENT_10[7] + (w * SPLIT_MOMENT_10[9])))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_9_10_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_9[0] + (w * (SPLIT_FORCE_9[2] + (w * (SPLIT_FORCE_9[4] + (w * (SPLIT_FORCE_9[6] + (w * SPLIT_FORCE_9[8])))))))) + (z * (SPLIT_FORCE_9[1] + (w * (SPLIT_FORCE_9[3] + (w * (SPLIT_FORCE_9[5] + (w * (SPLIT_FORCE_9[7] + (w * SPLIT_FORCE_9[9])))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_10[0] + (w * (SPLIT_MOMENT_10[2] + (w * (SPLIT_MOMENT_10[4] + (w * (SPLIT_MOMENT_10[6] + (w * (SPLIT_MOMENT_10[8] + (w * SPLIT_MOMENT_10[10])))))))))) + (z * (SPLIT_MOMENT_10[1] + (w * (SPLIT_MOMENT_10[3] + (w * (SPLIT_MOMENT_10[5] + (w * (SPLIT_MOMENT_10[7] + (w * SPLIT_MOMENT_10[9])))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_9_9_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_9[0] + (w * (SPLIT_FORCE_9[2] + (w * (SPLIT_FORCE_9[4] + (w * (SPLIT_FORCE_9[6] + (w * SPLIT_FORCE_9[8])))))))) + (z * (SPLIT_FORCE_9[1] + (w * (SPLIT_FORCE_9[3] + (w * (SPLIT_FORCE_9[5] + (w * (SPLIT_FORCE_9[7] + (w * SPLIT_FORCE_9[9])))))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_9[0] + (w * (SPLIT_MOMENT_9[2] + (w * (SPLIT_MOMENT_9[4] + (w * (SPLIT_MOMENT_9[6] + (w * SPLIT_MOMENT_9[8])))))))) + (z * (SPLIT_MOMENT_9[1] + (w * (SPLIT_MOMENT_9[3] + (w * (SPLIT_MOMENT_9[5] + (w * (SPLIT_MOMENT_9[7] + (w * SPLIT_MOMENT_9[9])))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_9_9_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_9[0] + (w * (SPLIT_FORCE_9[2] + (w * (SPLIT_FORCE_9[4] + (w * (SPLIT_FORCE_9[6] + (w * SPLIT_FORCE_9[8])))))))) + (z * (SPLIT_FORCE_9[1] + (w * (SPLIT_FORCE_9[3] + (w * (SPLIT_FORCE_9[5] + (w * (SPLIT_FORCE_9[7] + (w * SPLIT_FORCE_9[9])))))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_9[0] + (w * (SPLIT_MOMENT_9[2] + (w * (SPLIT_MOMENT_9[4] + (w * (SPLIT_MOMENT_9[6] + (w * SPLIT_MOMENT_9[8])))))))) + (z * (SPLIT_MOMENT_9[1] + (w * (SPLIT_MOMENT_9[3] + (w * (SPLIT_MOMENT_9[5] + (w * (SPLIT_MOMENT_9[7] + (w * SPLIT_MOMENT_9[9])))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_8_9_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_8[0] + (w * (SPLIT_FORCE_8[2] + (w * (SPLIT_FORCE_8[4] + (w * (SPLIT_FORCE_8[6] + (w * SPLIT_FORCE_8[8])))))))) + (z * (SPLIT_FORCE_8[1] + (w * (SPLIT_FORCE_8[3] + (w * (SPLIT_FORCE_8[5] + (w * SPLIT_FORCE_8[7])))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_9[0] + (w * (SPLIT_MOMENT_9[2] + (w * (SPLIT_MOMENT_9[4] + (w * (SPLIT_MOMENT_9[6] + (w * SPLIT_MOMENT_9[8])))))))) + (z * (SPLIT_MOMENT_9[1] + (w * (SPLIT_MOMENT_9[3] + (w * (SPLIT_MOMENT_9[5] + (w * (SPLIT_MOMENT_9[7] + (w * SPLIT_MOMENT_9[9])))))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_8_9_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_8[0] + (w * (SPLIT_FORCE_8[2] + (w * (SPLIT_FORCE_8[4] + (w * (SPLIT_FORCE_8[6] + (w * SPLIT_FORCE_8[8])))))))) + (z * (SPLIT_FORCE_8[1] + (w * (SPLIT_FORCE_8[3] + (w * (SPLIT_FORCE_8[5] + (w * SPLIT_FORCE_8[7])))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_9[0] + (w * (SPLIT_MOMENT_9[2] + (w * (SPLIT_MOMENT_9[4] + (w * (SPLIT_MOMENT_9[6] + (w * SPLIT_MOMENT_9[8])))))))) + (z * (SPLIT_MOMENT_9[1] + (w * (SPLIT_MOMENT_9[3] + (w * (SPLIT_MOMENT_9[5] + (w * (SPLIT_MOMENT_9[7] + (w * SPLIT_MOMENT_9[9])))))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_8_8_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_8[0] + (w * (SPLIT_FORCE_8[2] + (w * (SPLIT_FORCE_8[4] + (w * (SPLIT_FORCE_8[6] + (w * SPLIT_FORCE_8[8])))))))) + (z * (SPLIT_FORCE_8[1] + (w * (SPLIT_FORCE_8[3] + (w * (SPLIT_FORCE_8[5] + (w * SPLIT_FORCE_8[7])))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_8[0] + (w * (SPLIT_MOMENT_8[2] + (w * (SPLIT_MOMENT_8[4] + (w * (SPLIT_MOMENT_8[6] + (w * SPLIT_MOMENT_8[8])))))))) + (z * (SPLIT_MOMENT_8[1] + (w * (SPLIT_MOMENT_8[3] + (w * (SPLIT_MOMENT_8[5] + (w * SPLIT_MOMENT_8[7])))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_8_8_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_8[0] + (w * (SPLIT_FORCE_8[2] + (w * (SPLIT_FORCE_8[4] + (w * (SPLIT_FORCE_8[6] + (w * SPLIT_FORCE_8[8])))))))) + (z * (SPLIT_FORCE_8[1] + (w * (SPLIT_FORCE_8[3] + (w * (SPLIT_FORCE_8[5] + (w * SPLIT_FORCE_8[7])))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_8[0] + (w * (SPLIT_MOMENT_8[2] + (w * (SPLIT_MOMENT_8[4] + (w * (SPLIT_MOMENT_8[6] + (w * SPLIT_MOMENT_8[8])))))))) + (z * (SPLIT_MOMENT_8[1] + (w * (SPLIT_MOMENT_8[3] + (w * (SPLIT_MOMENT_8[5] + (w * SPLIT_MOMENT_8[7])))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_7_8_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_7[0] + (w * (SPLIT_FORCE_7[2] + (w * (SPLIT_FORCE_7[4] + (w * SPLIT_FORCE_7[6])))))) + (z * (SPLIT_FORCE_7[1] + (w * (SPLIT_FORCE_7[3] + (w * (SPLIT_FORCE_7[5] + (w * SPLIT_FORCE_7[7])))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_8[0] + (w * (SPLIT_MOMENT_8[2] + (w * (SPLIT_MOMENT_8[4] + (w * (SPLIT_MOMENT_8[6] + (w * SPLIT_MOMENT_8[8])))))))) + (z * (SPLIT_MOMENT_8[1] + (w * (SPLIT_MOMENT_8[3] + (w * (SPLIT_MOMENT_8[5] + (w * SPLIT_MOMENT_8[7])))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_7_8_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_7[0] + (w * (SPLIT_FORCE_7[2] + (w * (SPLIT_FORCE_7[4] + (w * SPLIT_FORCE_7[6])))))) + (z * (SPLIT_FORCE_7[1] + (w * (SPLIT_FORCE_7[3] + (w * (SPLIT_FORCE_7[5] + (w * SPLIT_FORCE_7[7])))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_8[0] + (w * (SPLIT_MOMENT_8[2] + (w * (SPLIT_MOMENT_8[4] + (w * (SPLIT_MOMENT_8[6] + (w * SPLIT_MOMENT_8[8])))))))) + (z * (SPLIT_MOMENT_8[1] + (w * (SPLIT_MOMENT_8[3] + (w * (SPLIT_MOMENT_8[5] + (w * SPLIT_MOMENT_8[7])))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_7_7_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_7[0] + (w * (SPLIT_FORCE_7[2] + (w * (SPLIT_FORCE_7[4] + (w * SPLIT_FORCE_7[6])))))) + (z * (SPLIT_FORCE_7[1] + (w * (SPLIT_FORCE_7[3] + (w * (SPLIT_FORCE_7[5] + (w * SPLIT_FORCE_7[7])))))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_7[0] + (w * (SPLIT_MOMENT_7[2] + (w * (SPLIT_MOMENT_7[4] + (w * SPLIT_MOMENT_7[6])))))) + (z * (SPLIT_MOMENT_7[1] + (w * (SPLIT_MOMENT_7[3] + (w * (SPLIT_MOMENT_7[5] + (w * SPLIT_MOMENT_7[7])))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_7_7_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_7[0] + (w * (SPLIT_FORCE_7[2] + (w * (SPLIT_FORCE_7[4] + (w * SPLIT_FORCE_7[6])))))) + (z * (SPLIT_FORCE_7[1] + (w * (SPLIT_FORCE_7[3] + (w * (SPLIT_FORCE_7[5] + (w * SPLIT_FORCE_7[7])))))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_7[0] + (w * (SPLIT_MOMENT_7[2] + (w * (SPLIT_MOMENT_7[4] + (w * SPLIT_MOMENT_7[6])))))) + (z * (SPLIT_MOMENT_7[1] + (w * (SPLIT_MOMENT_7[3] + (w * (SPLIT_MOMENT_7[5] + (w * SPLIT_MOMENT_7[7])))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_6_7_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_6[0] + (w * (SPLIT_FORCE_6[2] + (w * (SPLIT_FORCE_6[4] + (w * SPLIT_FORCE_6[6])))))) + (z * (SPLIT_FORCE_6[1] + (w * (SPLIT_FORCE_6[3] + (w * SPLIT_FORCE_6[5])))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_7[0] + (w * (SPLIT_MOMENT_7[2] + (w * (SPLIT_MOMENT_7[4] + (w * SPLIT_MOMENT_7[6])))))) + (z * (SPLIT_MOMENT_7[1] + (w * (SPLIT_MOMENT_7[3] + (w * (SPLIT_MOMENT_7[5] + (w * SPLIT_MOMENT_7[7])))))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_6_7_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_6[0] + (w * (SPLIT_FORCE_6[2] + (w * (SPLIT_FORCE_6[4] + (w * SPLIT_FORCE_6[6])))))) + (z * (SPLIT_FORCE_6[1] + (w * (SPLIT_FORCE_6[3] + (w * SPLIT_FORCE_6[5])))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_7[0] + (w * (SPLIT_MOMENT_7[2] + (w * (SPLIT_MOMENT_7[4] + (w * SPLIT_MOMENT_7[6])))))) + (z * (SPLIT_MOMENT_7[1] + (w * (SPLIT_MOMENT_7[3] + (w * (SPLIT_MOMENT_7[5] + (w * SPLIT_MOMENT_7[7])))))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)


@jit
def friction_split_6_6_loop(karr, out_f, out_m):  # pragma: no cover - compiled
    bad = 0
    for i in range(karr.size):
        k = karr[i]
        bad += not k >= 0.0
        ki = min(k, 1.0)
        kc = min(max(k, 1.0), 1e+150)
        u = 1.0 / max(k, 1.0)
        y = (math.sqrt((kc - 1.0) * (kc + 1.0)) * u if k <= 1e+150 else 1.0)
        z = y - 0.5
        w = z * z
        f_v = (1.0 - ki) * (1.0 + ki)
        af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
        m_v = (1.0 - ki) * (1.0 + ki)
        am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
        pf = (SPLIT_FORCE_6[0] + (w * (SPLIT_FORCE_6[2] + (w * (SPLIT_FORCE_6[4] + (w * SPLIT_FORCE_6[6])))))) + (z * (SPLIT_FORCE_6[1] + (w * (SPLIT_FORCE_6[3] + (w * SPLIT_FORCE_6[5])))))
        of = (af if k <= 1.0 else min(pf, 1.0))
        pm = (SPLIT_MOMENT_6[0] + (w * (SPLIT_MOMENT_6[2] + (w * (SPLIT_MOMENT_6[4] + (w * SPLIT_MOMENT_6[6])))))) + (z * (SPLIT_MOMENT_6[1] + (w * (SPLIT_MOMENT_6[3] + (w * SPLIT_MOMENT_6[5])))))
        om = (am if k <= 1.0 else pm * u)
        out_f[i] = of
        out_m[i] = om
    return bad


def friction_split_6_6_array(k):
    ki = numpy.minimum(k, 1.0)
    kc = numpy.minimum(numpy.maximum(k, 1.0), 1e+150)
    u = 1.0 / numpy.maximum(k, 1.0)
    y = numpy.where(k <= 1e+150, numpy.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)
    z = y - 0.5
    w = z * z
    f_v = (1.0 - ki) * (1.0 + ki)
    af = HERTZ_C_FORCE[0] * (ki * (3.0 + f_v))
    m_v = (1.0 - ki) * (1.0 + ki)
    am = HERTZ_C_MOMENT[0] * (3.0 + (m_v * (2.0 + (m_v * 3.0))))
    pf = (SPLIT_FORCE_6[0] + (w * (SPLIT_FORCE_6[2] + (w * (SPLIT_FORCE_6[4] + (w * SPLIT_FORCE_6[6])))))) + (z * (SPLIT_FORCE_6[1] + (w * (SPLIT_FORCE_6[3] + (w * SPLIT_FORCE_6[5])))))
    of = numpy.where(k <= 1.0, af, numpy.minimum(pf, 1.0))
    pm = (SPLIT_MOMENT_6[0] + (w * (SPLIT_MOMENT_6[2] + (w * (SPLIT_MOMENT_6[4] + (w * SPLIT_MOMENT_6[6])))))) + (z * (SPLIT_MOMENT_6[1] + (w * (SPLIT_MOMENT_6[3] + (w * SPLIT_MOMENT_6[5])))))
    om = numpy.where(k <= 1.0, am, pm * u)
    return (of, om)
