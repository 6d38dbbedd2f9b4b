* Source:     Pyomo MPS Writer
* Format:     Free MPS
*
NAME searchopt_joint
OBJSENSE
 MAX
ROWS
 N  x4687
 E  c_e_x4688_
 E  c_e_x4689_
 E  c_e_x4690_
 E  c_e_x4691_
 E  c_e_x4692_
 E  c_e_x4693_
 L  c_u_x4694_
 E  c_e_x4695_
 L  c_u_x4696_
 E  c_e_x4697_
 L  c_u_x4698_
 E  c_e_x4699_
 L  c_u_x4700_
 E  c_e_x4701_
 L  c_u_x4702_
 E  c_e_x4703_
 L  c_u_x4704_
 E  c_e_x4705_
 L  c_u_x4706_
 E  c_e_x4707_
 L  c_u_x4708_
 E  c_e_x4709_
 L  c_u_x4710_
 E  c_e_x4711_
 L  c_u_x4712_
 E  c_e_x4713_
 L  c_u_x4714_
 E  c_e_x4715_
 L  c_u_x4716_
 E  c_e_x4717_
 L  c_u_x4718_
 E  c_e_x4719_
 L  c_u_x4720_
 E  c_e_x4721_
 L  c_u_x4722_
 E  c_e_x4723_
 L  c_u_x4724_
 E  c_e_x4725_
 L  c_u_x4726_
 E  c_e_x4727_
 L  c_u_x4728_
 E  c_e_x4729_
 L  c_u_x4730_
 E  c_e_x4731_
 L  c_u_x4732_
 E  c_e_x4733_
 L  c_u_x4734_
 E  c_e_x4735_
 L  c_u_x4736_
 E  c_e_x4737_
 L  c_u_x4738_
 E  c_e_x4739_
 L  c_u_x4740_
 E  c_e_x4741_
 L  c_u_x4742_
 E  c_e_x4743_
 L  c_u_x4744_
 E  c_e_x4745_
 L  c_u_x4746_
 E  c_e_x4747_
 L  c_u_x4748_
 E  c_e_x4749_
 L  c_u_x4750_
 E  c_e_x4751_
 L  c_u_x4752_
 E  c_e_x4753_
 L  c_u_x4754_
 E  c_e_x4755_
 L  c_u_x4756_
 E  c_e_x4757_
 L  c_u_x4758_
 E  c_e_x4759_
 L  c_u_x4760_
 E  c_e_x4761_
 L  c_u_x4762_
 E  c_e_x4763_
 L  c_u_x4764_
 E  c_e_x4765_
 L  c_u_x4766_
 E  c_e_x4767_
 L  c_u_x4768_
 E  c_e_x4769_
 L  c_u_x4770_
 E  c_e_x4771_
 L  c_u_x4772_
 E  c_e_x4773_
 L  c_u_x4774_
 E  c_e_x4775_
 L  c_u_x4776_
 E  c_e_x4777_
 L  c_u_x4778_
 E  c_e_x4779_
 L  c_u_x4780_
 E  c_e_x4781_
 L  c_u_x4782_
 E  c_e_x4783_
 L  c_u_x4784_
 E  c_e_x4785_
 L  c_u_x4786_
 E  c_e_x4787_
 L  c_u_x4788_
 E  c_e_x4789_
 L  c_u_x4790_
 E  c_e_x4791_
 L  c_u_x4792_
 E  c_e_x4793_
 L  c_u_x4794_
 E  c_e_x4795_
 L  c_u_x4796_
 E  c_e_x4797_
 L  c_u_x4798_
 E  c_e_x4799_
 L  c_u_x4800_
 E  c_e_x4801_
 L  c_u_x4802_
 E  c_e_x4803_
 L  c_u_x4804_
 E  c_e_x4805_
 L  c_u_x4806_
 E  c_e_x4807_
 L  c_u_x4808_
 E  c_e_x4809_
 L  c_u_x4810_
 E  c_e_x4811_
 L  c_u_x4812_
 E  c_e_x4813_
 L  c_u_x4814_
 E  c_e_x4815_
 L  c_u_x4816_
 E  c_e_x4817_
 L  c_u_x4818_
 E  c_e_x4819_
 L  c_u_x4820_
 E  c_e_x4821_
 L  c_u_x4822_
 E  c_e_x4823_
 L  c_u_x4824_
 E  c_e_x4825_
 L  c_u_x4826_
 L  c_u_x4827_
 L  c_u_x4828_
 L  c_u_x4829_
 L  c_u_x4830_
 L  c_u_x4831_
 L  c_u_x4832_
 L  c_u_x4833_
 L  c_u_x4834_
 L  c_u_x4835_
 L  c_u_x4836_
 L  c_u_x4837_
 L  c_u_x4838_
 L  c_u_x4839_
 L  c_u_x4840_
 L  c_u_x4841_
 L  c_u_x4842_
 L  c_u_x4843_
 L  c_u_x4844_
 L  c_u_x4845_
 L  c_u_x4846_
 L  c_u_x4847_
 L  c_u_x4848_
 L  c_u_x4849_
 L  c_u_x4850_
 L  c_u_x4851_
 L  c_u_x4852_
 L  c_u_x4853_
 L  c_u_x4854_
 L  c_u_x4855_
 L  c_u_x4856_
 L  c_u_x4857_
 L  c_u_x4858_
 L  c_u_x4859_
 L  c_u_x4860_
 L  c_u_x4861_
 L  c_u_x4862_
 L  c_u_x4863_
 L  c_u_x4864_
 L  c_u_x4865_
 L  c_u_x4866_
 L  c_u_x4867_
 L  c_u_x4868_
 L  c_u_x4869_
 L  c_u_x4870_
 L  c_u_x4871_
 L  c_u_x4872_
 L  c_u_x4873_
 L  c_u_x4874_
 L  c_u_x4875_
 L  c_u_x4876_
 L  c_u_x4877_
 L  c_u_x4878_
 L  c_u_x4879_
 L  c_u_x4880_
 L  c_u_x4881_
 L  c_u_x4882_
 L  c_u_x4883_
 L  c_u_x4884_
 L  c_u_x4885_
 L  c_u_x4886_
 L  c_u_x4887_
 L  c_u_x4888_
 L  c_u_x4889_
 L  c_u_x4890_
 L  c_u_x4891_
 L  c_u_x4892_
 L  c_u_x4893_
 L  c_u_x4894_
 L  c_u_x4895_
 L  c_u_x4896_
 L  c_u_x4897_
 L  c_u_x4898_
 L  c_u_x4899_
 L  c_u_x4900_
 L  c_u_x4901_
 L  c_u_x4902_
 L  c_u_x4903_
 L  c_u_x4904_
 L  c_u_x4905_
 L  c_u_x4906_
 L  c_u_x4907_
 L  c_u_x4908_
 L  c_u_x4909_
 L  c_u_x4910_
 L  c_u_x4911_
 L  c_u_x4912_
 L  c_u_x4913_
 L  c_u_x4914_
 L  c_u_x4915_
 L  c_u_x4916_
 L  c_u_x4917_
 L  c_u_x4918_
 L  c_u_x4919_
 L  c_u_x4920_
 L  c_u_x4921_
 L  c_u_x4922_
 L  c_u_x4923_
 L  c_u_x4924_
 L  c_u_x4925_
 L  c_u_x4926_
 L  c_u_x4927_
 L  c_u_x4928_
 L  c_u_x4929_
 L  c_u_x4930_
 L  c_u_x4931_
 L  c_u_x4932_
 L  c_u_x4933_
 L  c_u_x4934_
 L  c_u_x4935_
 L  c_u_x4936_
 L  c_u_x4937_
 L  c_u_x4938_
 L  c_u_x4939_
 L  c_u_x4940_
 L  c_u_x4941_
 L  c_u_x4942_
 L  c_u_x4943_
 L  c_u_x4944_
 L  c_u_x4945_
 L  c_u_x4946_
 L  c_u_x4947_
 L  c_u_x4948_
 L  c_u_x4949_
 L  c_u_x4950_
 L  c_u_x4951_
 L  c_u_x4952_
 L  c_u_x4953_
 L  c_u_x4954_
 L  c_u_x4955_
 L  c_u_x4956_
 L  c_u_x4957_
 L  c_u_x4958_
 L  c_u_x4959_
 L  c_u_x4960_
 L  c_u_x4961_
 L  c_u_x4962_
 L  c_u_x4963_
 L  c_u_x4964_
 L  c_u_x4965_
 L  c_u_x4966_
 L  c_u_x4967_
 L  c_u_x4968_
 L  c_u_x4969_
 L  c_u_x4970_
 L  c_u_x4971_
 L  c_u_x4972_
 L  c_u_x4973_
 L  c_u_x4974_
 L  c_u_x4975_
 L  c_u_x4976_
 L  c_u_x4977_
 L  c_u_x4978_
 L  c_u_x4979_
 L  c_u_x4980_
 L  c_u_x4981_
 L  c_u_x4982_
 L  c_u_x4983_
 L  c_u_x4984_
 L  c_u_x4985_
 L  c_u_x4986_
 L  c_u_x4987_
 L  c_u_x4988_
 L  c_u_x4989_
 L  c_u_x4990_
 L  c_u_x4991_
 L  c_u_x4992_
 L  c_u_x4993_
 L  c_u_x4994_
 L  c_u_x4995_
 L  c_u_x4996_
 L  c_u_x4997_
 L  c_u_x4998_
 L  c_u_x4999_
 L  c_u_x5000_
 L  c_u_x5001_
 L  c_u_x5002_
 L  c_u_x5003_
 L  c_u_x5004_
 L  c_u_x5005_
 L  c_u_x5006_
 L  c_u_x5007_
 L  c_u_x5008_
 L  c_u_x5009_
 L  c_u_x5010_
 L  c_u_x5011_
 L  c_u_x5012_
 L  c_u_x5013_
 L  c_u_x5014_
 L  c_u_x5015_
 L  c_u_x5016_
 L  c_u_x5017_
 L  c_u_x5018_
 L  c_u_x5019_
 L  c_u_x5020_
 L  c_u_x5021_
 L  c_u_x5022_
 L  c_u_x5023_
 L  c_u_x5024_
 L  c_u_x5025_
 L  c_u_x5026_
 L  c_u_x5027_
 L  c_u_x5028_
 L  c_u_x5029_
 L  c_u_x5030_
 L  c_u_x5031_
 L  c_u_x5032_
 L  c_u_x5033_
 L  c_u_x5034_
 L  c_u_x5035_
 L  c_u_x5036_
 L  c_u_x5037_
 L  c_u_x5038_
 L  c_u_x5039_
 L  c_u_x5040_
 L  c_u_x5041_
 L  c_u_x5042_
 L  c_u_x5043_
 L  c_u_x5044_
 L  c_u_x5045_
 L  c_u_x5046_
 L  c_u_x5047_
 L  c_u_x5048_
 L  c_u_x5049_
 L  c_u_x5050_
 L  c_u_x5051_
 L  c_u_x5052_
 L  c_u_x5053_
 L  c_u_x5054_
 L  c_u_x5055_
 L  c_u_x5056_
 L  c_u_x5057_
 L  c_u_x5058_
 L  c_u_x5059_
 L  c_u_x5060_
 L  c_u_x5061_
 L  c_u_x5062_
 L  c_u_x5063_
 L  c_u_x5064_
 L  c_u_x5065_
 L  c_u_x5066_
 L  c_u_x5067_
 L  c_u_x5068_
 L  c_u_x5069_
 L  c_u_x5070_
 L  c_u_x5071_
 L  c_u_x5072_
 L  c_u_x5073_
 L  c_u_x5074_
 L  c_u_x5075_
 L  c_u_x5076_
 L  c_u_x5077_
 L  c_u_x5078_
 L  c_u_x5079_
 L  c_u_x5080_
 L  c_u_x5081_
 L  c_u_x5082_
 L  c_u_x5083_
 L  c_u_x5084_
 L  c_u_x5085_
 L  c_u_x5086_
 L  c_u_x5087_
 L  c_u_x5088_
 L  c_u_x5089_
 L  c_u_x5090_
 L  c_u_x5091_
 L  c_u_x5092_
 L  c_u_x5093_
 L  c_u_x5094_
 L  c_u_x5095_
 L  c_u_x5096_
 L  c_u_x5097_
 L  c_u_x5098_
 L  c_u_x5099_
 L  c_u_x5100_
 L  c_u_x5101_
 L  c_u_x5102_
 L  c_u_x5103_
 L  c_u_x5104_
 L  c_u_x5105_
 L  c_u_x5106_
 L  c_u_x5107_
 L  c_u_x5108_
 L  c_u_x5109_
 L  c_u_x5110_
 L  c_u_x5111_
 L  c_u_x5112_
 L  c_u_x5113_
 L  c_u_x5114_
 L  c_u_x5115_
 L  c_u_x5116_
 L  c_u_x5117_
 L  c_u_x5118_
 L  c_u_x5119_
 L  c_u_x5120_
 L  c_u_x5121_
 L  c_u_x5122_
 L  c_u_x5123_
 L  c_u_x5124_
 L  c_u_x5125_
 L  c_u_x5126_
 L  c_u_x5127_
 L  c_u_x5128_
 L  c_u_x5129_
 L  c_u_x5130_
 L  c_u_x5131_
 L  c_u_x5132_
 L  c_u_x5133_
 L  c_u_x5134_
 L  c_u_x5135_
 L  c_u_x5136_
 L  c_u_x5137_
 L  c_u_x5138_
 L  c_u_x5139_
 L  c_u_x5140_
 L  c_u_x5141_
 L  c_u_x5142_
 L  c_u_x5143_
 L  c_u_x5144_
 L  c_u_x5145_
 L  c_u_x5146_
 L  c_u_x5147_
 L  c_u_x5148_
 L  c_u_x5149_
 L  c_u_x5150_
 L  c_u_x5151_
 L  c_u_x5152_
 L  c_u_x5153_
 L  c_u_x5154_
 L  c_u_x5155_
 L  c_u_x5156_
 L  c_u_x5157_
 L  c_u_x5158_
 L  c_u_x5159_
 L  c_u_x5160_
 L  c_u_x5161_
 L  c_u_x5162_
 L  c_u_x5163_
 L  c_u_x5164_
 L  c_u_x5165_
 L  c_u_x5166_
 L  c_u_x5167_
 L  c_u_x5168_
 L  c_u_x5169_
 L  c_u_x5170_
 L  c_u_x5171_
 L  c_u_x5172_
 L  c_u_x5173_
 L  c_u_x5174_
 L  c_u_x5175_
 L  c_u_x5176_
 L  c_u_x5177_
 L  c_u_x5178_
 L  c_u_x5179_
 L  c_u_x5180_
 L  c_u_x5181_
 L  c_u_x5182_
 L  c_u_x5183_
 L  c_u_x5184_
 L  c_u_x5185_
 L  c_u_x5186_
 L  c_u_x5187_
 L  c_u_x5188_
 L  c_u_x5189_
 L  c_u_x5190_
 L  c_u_x5191_
 L  c_u_x5192_
 L  c_u_x5193_
 L  c_u_x5194_
 L  c_u_x5195_
 L  c_u_x5196_
 L  c_u_x5197_
 L  c_u_x5198_
 L  c_u_x5199_
 L  c_u_x5200_
 L  c_u_x5201_
 L  c_u_x5202_
 L  c_u_x5203_
 L  c_u_x5204_
 L  c_u_x5205_
 L  c_u_x5206_
 L  c_u_x5207_
 L  c_u_x5208_
 L  c_u_x5209_
 L  c_u_x5210_
 L  c_u_x5211_
 L  c_u_x5212_
 L  c_u_x5213_
 L  c_u_x5214_
 L  c_u_x5215_
 L  c_u_x5216_
 L  c_u_x5217_
 L  c_u_x5218_
 L  c_u_x5219_
 L  c_u_x5220_
 L  c_u_x5221_
 L  c_u_x5222_
 L  c_u_x5223_
 L  c_u_x5224_
 L  c_u_x5225_
 L  c_u_x5226_
 L  c_u_x5227_
 L  c_u_x5228_
 L  c_u_x5229_
 L  c_u_x5230_
 L  c_u_x5231_
 L  c_u_x5232_
 L  c_u_x5233_
 L  c_u_x5234_
 L  c_u_x5235_
 L  c_u_x5236_
 L  c_u_x5237_
 L  c_u_x5238_
 L  c_u_x5239_
 L  c_u_x5240_
 L  c_u_x5241_
 L  c_u_x5242_
 L  c_u_x5243_
 L  c_u_x5244_
 L  c_u_x5245_
 L  c_u_x5246_
 L  c_u_x5247_
 L  c_u_x5248_
 L  c_u_x5249_
 L  c_u_x5250_
 L  c_u_x5251_
 L  c_u_x5252_
 L  c_u_x5253_
 L  c_u_x5254_
 L  c_u_x5255_
 L  c_u_x5256_
 L  c_u_x5257_
 L  c_u_x5258_
 L  c_u_x5259_
 L  c_u_x5260_
 L  c_u_x5261_
 L  c_u_x5262_
 L  c_u_x5263_
 L  c_u_x5264_
 L  c_u_x5265_
 L  c_u_x5266_
 L  c_u_x5267_
 L  c_u_x5268_
 L  c_u_x5269_
 L  c_u_x5270_
 L  c_u_x5271_
 L  c_u_x5272_
 L  c_u_x5273_
 L  c_u_x5274_
 L  c_u_x5275_
 L  c_u_x5276_
 L  c_u_x5277_
 L  c_u_x5278_
 L  c_u_x5279_
 L  c_u_x5280_
 L  c_u_x5281_
 L  c_u_x5282_
 L  c_u_x5283_
 L  c_u_x5284_
 L  c_u_x5285_
 L  c_u_x5286_
 L  c_u_x5287_
 L  c_u_x5288_
 L  c_u_x5289_
 L  c_u_x5290_
 L  c_u_x5291_
 L  c_u_x5292_
 L  c_u_x5293_
 L  c_u_x5294_
 L  c_u_x5295_
 L  c_u_x5296_
 L  c_u_x5297_
 L  c_u_x5298_
 L  c_u_x5299_
 L  c_u_x5300_
 L  c_u_x5301_
 L  c_u_x5302_
 L  c_u_x5303_
 L  c_u_x5304_
 L  c_u_x5305_
 L  c_u_x5306_
 L  c_u_x5307_
 L  c_u_x5308_
 L  c_u_x5309_
 L  c_u_x5310_
 L  c_u_x5311_
 L  c_u_x5312_
 L  c_u_x5313_
 L  c_u_x5314_
 L  c_u_x5315_
 L  c_u_x5316_
 L  c_u_x5317_
 L  c_u_x5318_
 L  c_u_x5319_
 L  c_u_x5320_
 L  c_u_x5321_
 L  c_u_x5322_
 L  c_u_x5323_
 L  c_u_x5324_
 L  c_u_x5325_
 L  c_u_x5326_
 L  c_u_x5327_
 L  c_u_x5328_
 L  c_u_x5329_
 L  c_u_x5330_
 L  c_u_x5331_
 L  c_u_x5332_
 L  c_u_x5333_
 L  c_u_x5334_
 L  c_u_x5335_
 L  c_u_x5336_
 L  c_u_x5337_
 L  c_u_x5338_
 L  c_u_x5339_
 L  c_u_x5340_
 L  c_u_x5341_
 L  c_u_x5342_
 L  c_u_x5343_
 L  c_u_x5344_
 L  c_u_x5345_
 L  c_u_x5346_
 L  c_u_x5347_
 L  c_u_x5348_
 L  c_u_x5349_
 L  c_u_x5350_
 L  c_u_x5351_
 L  c_u_x5352_
 L  c_u_x5353_
 L  c_u_x5354_
 L  c_u_x5355_
 L  c_u_x5356_
 L  c_u_x5357_
 L  c_u_x5358_
 L  c_u_x5359_
 L  c_u_x5360_
 L  c_u_x5361_
 L  c_u_x5362_
 L  c_u_x5363_
 L  c_u_x5364_
 L  c_u_x5365_
 L  c_u_x5366_
 L  c_u_x5367_
 L  c_u_x5368_
 L  c_u_x5369_
 L  c_u_x5370_
 L  c_u_x5371_
 L  c_u_x5372_
 L  c_u_x5373_
 L  c_u_x5374_
 L  c_u_x5375_
 L  c_u_x5376_
 L  c_u_x5377_
 L  c_u_x5378_
 L  c_u_x5379_
 L  c_u_x5380_
 L  c_u_x5381_
 L  c_u_x5382_
 L  c_u_x5383_
 L  c_u_x5384_
 L  c_u_x5385_
 L  c_u_x5386_
 L  c_u_x5387_
 L  c_u_x5388_
 L  c_u_x5389_
 L  c_u_x5390_
 L  c_u_x5391_
 L  c_u_x5392_
 L  c_u_x5393_
 L  c_u_x5394_
 L  c_u_x5395_
 L  c_u_x5396_
 L  c_u_x5397_
 L  c_u_x5398_
 L  c_u_x5399_
 L  c_u_x5400_
 L  c_u_x5401_
 L  c_u_x5402_
 L  c_u_x5403_
 L  c_u_x5404_
 L  c_u_x5405_
 L  c_u_x5406_
 L  c_u_x5407_
 L  c_u_x5408_
 L  c_u_x5409_
 L  c_u_x5410_
 L  c_u_x5411_
 L  c_u_x5412_
 L  c_u_x5413_
 L  c_u_x5414_
 L  c_u_x5415_
 L  c_u_x5416_
 L  c_u_x5417_
 L  c_u_x5418_
 L  c_u_x5419_
 L  c_u_x5420_
 L  c_u_x5421_
 L  c_u_x5422_
 L  c_u_x5423_
 L  c_u_x5424_
 L  c_u_x5425_
 L  c_u_x5426_
 L  c_u_x5427_
 L  c_u_x5428_
 L  c_u_x5429_
 L  c_u_x5430_
 L  c_u_x5431_
 L  c_u_x5432_
 L  c_u_x5433_
 L  c_u_x5434_
 L  c_u_x5435_
 L  c_u_x5436_
 L  c_u_x5437_
 L  c_u_x5438_
 L  c_u_x5439_
 L  c_u_x5440_
 L  c_u_x5441_
 L  c_u_x5442_
 L  c_u_x5443_
 L  c_u_x5444_
 L  c_u_x5445_
 L  c_u_x5446_
 L  c_u_x5447_
 L  c_u_x5448_
 L  c_u_x5449_
 L  c_u_x5450_
 L  c_u_x5451_
 L  c_u_x5452_
 L  c_u_x5453_
 L  c_u_x5454_
 L  c_u_x5455_
 L  c_u_x5456_
 L  c_u_x5457_
 L  c_u_x5458_
 L  c_u_x5459_
 L  c_u_x5460_
 L  c_u_x5461_
 L  c_u_x5462_
 L  c_u_x5463_
 L  c_u_x5464_
 L  c_u_x5465_
 L  c_u_x5466_
 L  c_u_x5467_
 L  c_u_x5468_
 L  c_u_x5469_
 L  c_u_x5470_
 L  c_u_x5471_
 L  c_u_x5472_
 L  c_u_x5473_
 L  c_u_x5474_
 L  c_u_x5475_
 L  c_u_x5476_
 L  c_u_x5477_
 L  c_u_x5478_
 L  c_u_x5479_
 L  c_u_x5480_
 L  c_u_x5481_
 L  c_u_x5482_
 L  c_u_x5483_
 L  c_u_x5484_
 L  c_u_x5485_
 L  c_u_x5486_
 L  c_u_x5487_
 L  c_u_x5488_
 L  c_u_x5489_
 L  c_u_x5490_
 L  c_u_x5491_
 L  c_u_x5492_
 L  c_u_x5493_
 L  c_u_x5494_
 L  c_u_x5495_
 L  c_u_x5496_
 L  c_u_x5497_
 L  c_u_x5498_
 L  c_u_x5499_
 L  c_u_x5500_
 L  c_u_x5501_
 L  c_u_x5502_
 L  c_u_x5503_
 L  c_u_x5504_
 L  c_u_x5505_
 L  c_u_x5506_
 L  c_u_x5507_
 L  c_u_x5508_
 L  c_u_x5509_
 L  c_u_x5510_
 L  c_u_x5511_
 L  c_u_x5512_
 L  c_u_x5513_
 L  c_u_x5514_
 L  c_u_x5515_
 L  c_u_x5516_
 L  c_u_x5517_
 L  c_u_x5518_
 L  c_u_x5519_
 L  c_u_x5520_
 L  c_u_x5521_
 L  c_u_x5522_
 L  c_u_x5523_
 L  c_u_x5524_
 L  c_u_x5525_
 L  c_u_x5526_
 L  c_u_x5527_
 L  c_u_x5528_
 L  c_u_x5529_
 L  c_u_x5530_
 L  c_u_x5531_
 L  c_u_x5532_
 L  c_u_x5533_
 L  c_u_x5534_
 L  c_u_x5535_
 L  c_u_x5536_
 L  c_u_x5537_
 L  c_u_x5538_
 L  c_u_x5539_
 L  c_u_x5540_
 L  c_u_x5541_
 L  c_u_x5542_
 L  c_u_x5543_
 L  c_u_x5544_
 L  c_u_x5545_
 L  c_u_x5546_
 L  c_u_x5547_
 L  c_u_x5548_
 L  c_u_x5549_
 L  c_u_x5550_
 L  c_u_x5551_
 L  c_u_x5552_
 L  c_u_x5553_
 L  c_u_x5554_
 L  c_u_x5555_
 L  c_u_x5556_
 L  c_u_x5557_
 L  c_u_x5558_
 L  c_u_x5559_
 L  c_u_x5560_
 L  c_u_x5561_
 L  c_u_x5562_
 L  c_u_x5563_
 L  c_u_x5564_
 L  c_u_x5565_
 L  c_u_x5566_
 L  c_u_x5567_
 L  c_u_x5568_
 L  c_u_x5569_
 L  c_u_x5570_
 L  c_u_x5571_
 L  c_u_x5572_
 L  c_u_x5573_
 L  c_u_x5574_
 L  c_u_x5575_
 L  c_u_x5576_
 L  c_u_x5577_
 L  c_u_x5578_
 L  c_u_x5579_
 L  c_u_x5580_
 L  c_u_x5581_
 L  c_u_x5582_
 L  c_u_x5583_
 L  c_u_x5584_
 L  c_u_x5585_
 L  c_u_x5586_
 L  c_u_x5587_
 L  c_u_x5588_
 L  c_u_x5589_
 L  c_u_x5590_
 L  c_u_x5591_
 L  c_u_x5592_
 L  c_u_x5593_
 L  c_u_x5594_
 L  c_u_x5595_
 L  c_u_x5596_
 L  c_u_x5597_
 L  c_u_x5598_
 L  c_u_x5599_
 L  c_u_x5600_
 L  c_u_x5601_
 L  c_u_x5602_
 L  c_u_x5603_
 L  c_u_x5604_
 L  c_u_x5605_
 L  c_u_x5606_
 L  c_u_x5607_
 L  c_u_x5608_
 L  c_u_x5609_
 L  c_u_x5610_
 L  c_u_x5611_
 L  c_u_x5612_
 L  c_u_x5613_
 L  c_u_x5614_
 L  c_u_x5615_
 L  c_u_x5616_
 L  c_u_x5617_
 L  c_u_x5618_
 L  c_u_x5619_
 L  c_u_x5620_
 L  c_u_x5621_
 L  c_u_x5622_
 L  c_u_x5623_
 L  c_u_x5624_
 L  c_u_x5625_
 L  c_u_x5626_
 L  c_u_x5627_
 L  c_u_x5628_
 L  c_u_x5629_
 L  c_u_x5630_
 L  c_u_x5631_
 L  c_u_x5632_
 L  c_u_x5633_
 L  c_u_x5634_
 L  c_u_x5635_
 L  c_u_x5636_
 L  c_u_x5637_
 L  c_u_x5638_
 L  c_u_x5639_
 L  c_u_x5640_
 L  c_u_x5641_
 L  c_u_x5642_
 L  c_u_x5643_
 L  c_u_x5644_
 L  c_u_x5645_
 L  c_u_x5646_
 L  c_u_x5647_
 L  c_u_x5648_
 L  c_u_x5649_
 L  c_u_x5650_
 L  c_u_x5651_
 L  c_u_x5652_
 L  c_u_x5653_
 L  c_u_x5654_
 L  c_u_x5655_
 L  c_u_x5656_
 L  c_u_x5657_
 L  c_u_x5658_
 L  c_u_x5659_
 L  c_u_x5660_
 L  c_u_x5661_
 L  c_u_x5662_
 L  c_u_x5663_
 L  c_u_x5664_
 L  c_u_x5665_
 L  c_u_x5666_
 L  c_u_x5667_
 L  c_u_x5668_
 L  c_u_x5669_
 L  c_u_x5670_
 L  c_u_x5671_
 L  c_u_x5672_
 L  c_u_x5673_
 L  c_u_x5674_
 L  c_u_x5675_
 L  c_u_x5676_
 L  c_u_x5677_
 L  c_u_x5678_
 L  c_u_x5679_
 L  c_u_x5680_
 L  c_u_x5681_
 L  c_u_x5682_
 L  c_u_x5683_
 L  c_u_x5684_
 L  c_u_x5685_
 L  c_u_x5686_
 L  c_u_x5687_
 L  c_u_x5688_
 L  c_u_x5689_
 L  c_u_x5690_
 L  c_u_x5691_
 L  c_u_x5692_
 L  c_u_x5693_
 L  c_u_x5694_
 L  c_u_x5695_
 L  c_u_x5696_
 L  c_u_x5697_
 L  c_u_x5698_
 L  c_u_x5699_
 L  c_u_x5700_
 L  c_u_x5701_
 L  c_u_x5702_
 L  c_u_x5703_
 L  c_u_x5704_
 L  c_u_x5705_
 L  c_u_x5706_
 L  c_u_x5707_
 L  c_u_x5708_
 L  c_u_x5709_
 L  c_u_x5710_
 L  c_u_x5711_
 L  c_u_x5712_
 L  c_u_x5713_
 L  c_u_x5714_
 L  c_u_x5715_
 L  c_u_x5716_
 L  c_u_x5717_
 L  c_u_x5718_
 L  c_u_x5719_
 L  c_u_x5720_
 L  c_u_x5721_
 L  c_u_x5722_
 L  c_u_x5723_
 L  c_u_x5724_
 L  c_u_x5725_
 L  c_u_x5726_
 L  c_u_x5727_
 L  c_u_x5728_
 L  c_u_x5729_
 L  c_u_x5730_
 L  c_u_x5731_
 L  c_u_x5732_
 L  c_u_x5733_
 L  c_u_x5734_
 L  c_u_x5735_
 L  c_u_x5736_
 L  c_u_x5737_
 L  c_u_x5738_
 L  c_u_x5739_
 L  c_u_x5740_
 L  c_u_x5741_
 L  c_u_x5742_
 L  c_u_x5743_
 L  c_u_x5744_
 L  c_u_x5745_
 L  c_u_x5746_
 L  c_u_x5747_
 L  c_u_x5748_
 L  c_u_x5749_
 L  c_u_x5750_
 L  c_u_x5751_
 L  c_u_x5752_
 L  c_u_x5753_
 L  c_u_x5754_
 L  c_u_x5755_
 L  c_u_x5756_
 L  c_u_x5757_
 L  c_u_x5758_
 L  c_u_x5759_
 L  c_u_x5760_
 L  c_u_x5761_
 L  c_u_x5762_
 L  c_u_x5763_
 L  c_u_x5764_
 L  c_u_x5765_
 L  c_u_x5766_
 L  c_u_x5767_
 L  c_u_x5768_
 L  c_u_x5769_
 L  c_u_x5770_
 L  c_u_x5771_
 L  c_u_x5772_
 L  c_u_x5773_
 L  c_u_x5774_
 L  c_u_x5775_
 L  c_u_x5776_
 L  c_u_x5777_
 L  c_u_x5778_
 L  c_u_x5779_
 L  c_u_x5780_
 L  c_u_x5781_
 L  c_u_x5782_
 L  c_u_x5783_
 L  c_u_x5784_
 L  c_u_x5785_
 L  c_u_x5786_
 L  c_u_x5787_
 L  c_u_x5788_
 L  c_u_x5789_
 L  c_u_x5790_
 L  c_u_x5791_
 L  c_u_x5792_
 L  c_u_x5793_
 L  c_u_x5794_
 L  c_u_x5795_
 L  c_u_x5796_
 L  c_u_x5797_
 L  c_u_x5798_
 L  c_u_x5799_
 L  c_u_x5800_
 L  c_u_x5801_
 L  c_u_x5802_
 L  c_u_x5803_
 L  c_u_x5804_
 L  c_u_x5805_
 L  c_u_x5806_
 L  c_u_x5807_
 L  c_u_x5808_
 L  c_u_x5809_
 L  c_u_x5810_
 L  c_u_x5811_
 L  c_u_x5812_
 L  c_u_x5813_
 L  c_u_x5814_
 L  c_u_x5815_
 L  c_u_x5816_
 L  c_u_x5817_
 L  c_u_x5818_
 L  c_u_x5819_
 L  c_u_x5820_
 L  c_u_x5821_
 L  c_u_x5822_
 L  c_u_x5823_
 L  c_u_x5824_
 L  c_u_x5825_
 L  c_u_x5826_
 L  c_u_x5827_
 L  c_u_x5828_
 L  c_u_x5829_
 L  c_u_x5830_
 L  c_u_x5831_
 L  c_u_x5832_
 L  c_u_x5833_
 L  c_u_x5834_
 L  c_u_x5835_
 L  c_u_x5836_
 L  c_u_x5837_
 L  c_u_x5838_
 L  c_u_x5839_
 L  c_u_x5840_
 L  c_u_x5841_
 L  c_u_x5842_
 L  c_u_x5843_
 L  c_u_x5844_
COLUMNS
     x1 x4687 0.001643407173656552
     x1 c_e_x4689_ -1
     x1 c_u_x5765_ -1
     x2 x4687 0.002185068282462635
     x2 c_e_x4689_ -1
     x3 x4687 0.0011017460648504685
     x3 c_e_x4689_ -1
     x3 c_u_x5481_ -1
     x4 c_e_x4689_ -1
     x4 c_u_x4827_ -1
     x4 c_u_x5481_ -1
     x4 c_u_x5765_ -1
     x5 c_e_x4689_ -1
     x5 c_u_x4828_ -1
     x6 x4687 0.00056008495604438534
     x6 c_e_x4689_ -1
     x6 c_u_x5469_ -1
     x6 c_u_x5473_ -1
     x6 c_u_x5732_ -1
     x7 c_e_x4689_ -1
     x7 c_u_x4835_ -1
     x7 c_u_x5666_ -1
     x7 c_u_x5732_ -1
     x7 c_u_x5829_ -1
     x8 c_e_x4689_ -1
     x8 c_u_x4836_ -1
     x8 c_u_x5829_ -1
     x9 c_e_x4689_ -1
     x9 c_u_x4837_ -1
     x10 c_e_x4689_ -1
     x10 c_u_x4838_ -1
     x11 c_e_x4689_ -1
     x11 c_u_x4847_ -1
     x11 c_u_x5613_ -1
     x11 c_u_x5663_ -1
     x11 c_u_x5814_ -1
     x11 c_u_x5818_ -1
     x12 c_e_x4689_ -1
     x12 c_u_x4848_ -1
     x12 c_u_x5469_ -1
     x12 c_u_x5595_ -1
     x12 c_u_x5663_ -1
     x12 c_u_x5696_ -1
     x13 c_e_x4689_ -1
     x13 c_u_x4849_ -1
     x13 c_u_x5595_ -1
     x13 c_u_x5666_ -1
     x13 c_u_x5710_ -1
     x14 c_e_x4689_ -1
     x14 c_u_x4850_ -1
     x14 c_u_x5543_ -1
     x14 c_u_x5710_ -1
     x14 c_u_x5798_ -1
     x15 c_e_x4689_ -1
     x15 c_u_x4851_ -1
     x15 c_u_x5543_ -1
     x15 c_u_x5629_ -1
     x15 c_u_x5657_ -1
     x16 c_e_x4689_ -1
     x16 c_u_x4852_ -1
     x16 c_u_x5598_ -1
     x17 c_e_x4689_ -1
     x17 c_u_x4863_ -1
     x17 c_u_x5472_ -1
     x17 c_u_x5478_ -1
     x17 c_u_x5809_ -1
     x18 c_e_x4689_ -1
     x18 c_u_x4864_ -1
     x18 c_u_x5521_ -1
     x18 c_u_x5623_ -1
     x19 c_e_x4689_ -1
     x19 c_u_x4865_ -1
     x19 c_u_x5484_ -1
     x19 c_u_x5521_ -1
     x19 c_u_x5689_ -1
     x19 c_u_x5776_ -1
     x19 c_u_x5798_ -1
     x20 c_e_x4689_ -1
     x20 c_u_x4866_ -1
     x20 c_u_x5484_ -1
     x20 c_u_x5510_ -1
     x20 c_u_x5629_ -1
     x21 c_e_x4689_ -1
     x21 c_u_x4867_ -1
     x21 c_u_x5510_ -1
     x21 c_u_x5553_ -1
     x22 c_e_x4689_ -1
     x22 c_u_x4882_ -1
     x22 c_u_x5569_ -1
     x22 c_u_x5623_ -1
     x22 c_u_x5632_ -1
     x22 c_u_x5730_ -1
     x23 c_e_x4689_ -1
     x23 c_u_x4883_ -1
     x23 c_u_x5498_ -1
     x23 c_u_x5499_ -1
     x23 c_u_x5569_ -1
     x23 c_u_x5667_ -1
     x23 c_u_x5731_ -1
     x23 c_u_x5776_ -1
     x24 c_e_x4689_ -1
     x24 c_u_x4884_ -1
     x24 c_u_x5443_ -1
     x24 c_u_x5499_ -1
     x24 c_u_x5599_ -1
     x24 c_u_x5783_ -1
     x25 c_e_x4690_ -1
     x25 c_u_x4827_ -1
     x25 c_u_x5481_ -1
     x25 c_u_x5765_ -1
     x26 c_e_x4690_ -1
     x26 c_u_x4828_ -1
     x27 c_e_x4690_ -1
     x27 c_u_x4835_ -1
     x27 c_u_x5666_ -1
     x27 c_u_x5732_ -1
     x27 c_u_x5829_ -1
     x28 c_e_x4690_ -1
     x28 c_u_x4836_ -1
     x28 c_u_x5829_ -1
     x29 c_e_x4690_ -1
     x29 c_u_x4837_ -1
     x30 c_e_x4690_ -1
     x30 c_u_x4838_ -1
     x31 c_e_x4690_ -1
     x31 c_u_x4848_ -1
     x31 c_u_x5469_ -1
     x31 c_u_x5595_ -1
     x31 c_u_x5663_ -1
     x31 c_u_x5696_ -1
     x32 c_e_x4690_ -1
     x32 c_u_x4849_ -1
     x32 c_u_x5595_ -1
     x32 c_u_x5666_ -1
     x32 c_u_x5710_ -1
     x33 c_e_x4690_ -1
     x33 c_u_x4850_ -1
     x33 c_u_x5543_ -1
     x33 c_u_x5710_ -1
     x33 c_u_x5798_ -1
     x34 c_e_x4690_ -1
     x34 c_u_x4851_ -1
     x34 c_u_x5543_ -1
     x34 c_u_x5629_ -1
     x34 c_u_x5657_ -1
     x35 c_e_x4690_ -1
     x35 c_u_x4852_ -1
     x35 c_u_x5657_ -1
     x36 x4687 1.8423847238302142e-05
     x36 c_e_x4690_ -1
     x36 c_u_x5598_ -1
     x37 c_e_x4690_ -1
     x37 c_u_x4863_ -1
     x37 c_u_x5472_ -1
     x37 c_u_x5478_ -1
     x37 c_u_x5809_ -1
     x38 c_e_x4690_ -1
     x38 c_u_x4864_ -1
     x38 c_u_x5521_ -1
     x38 c_u_x5623_ -1
     x39 c_e_x4690_ -1
     x39 c_u_x4865_ -1
     x39 c_u_x5484_ -1
     x39 c_u_x5521_ -1
     x39 c_u_x5689_ -1
     x39 c_u_x5776_ -1
     x39 c_u_x5798_ -1
     x40 c_e_x4690_ -1
     x40 c_u_x4866_ -1
     x40 c_u_x5484_ -1
     x40 c_u_x5510_ -1
     x40 c_u_x5629_ -1
     x41 c_e_x4690_ -1
     x41 c_u_x4867_ -1
     x41 c_u_x5510_ -1
     x41 c_u_x5553_ -1
     x42 c_e_x4690_ -1
     x42 c_u_x4868_ -1
     x42 c_u_x5544_ -1
     x42 c_u_x5553_ -1
     x43 c_e_x4690_ -1
     x43 c_u_x4882_ -1
     x43 c_u_x5569_ -1
     x43 c_u_x5623_ -1
     x43 c_u_x5632_ -1
     x43 c_u_x5730_ -1
     x44 c_e_x4690_ -1
     x44 c_u_x4883_ -1
     x44 c_u_x5498_ -1
     x44 c_u_x5499_ -1
     x44 c_u_x5569_ -1
     x44 c_u_x5667_ -1
     x44 c_u_x5689_ -1
     x44 c_u_x5731_ -1
     x44 c_u_x5776_ -1
     x45 c_e_x4690_ -1
     x45 c_u_x4884_ -1
     x45 c_u_x5443_ -1
     x45 c_u_x5499_ -1
     x45 c_u_x5599_ -1
     x46 c_e_x4690_ -1
     x46 c_u_x4885_ -1
     x46 c_u_x5599_ -1
     x46 c_u_x5762_ -1
     x46 c_u_x5783_ -1
     x47 c_e_x4690_ -1
     x47 c_u_x4911_ -1
     x47 c_u_x5450_ -1
     x47 c_u_x5498_ -1
     x47 c_u_x5701_ -1
     x47 c_u_x5731_ -1
     x47 c_u_x5828_ -1
     x48 c_e_x4690_ -1
     x48 c_u_x4912_ -1
     x48 c_u_x5443_ -1
     x48 c_u_x5449_ -1
     x48 c_u_x5450_ -1
     x48 c_u_x5600_ -1
     x48 c_u_x5799_ -1
     x49 c_e_x4691_ -1
     x49 c_u_x4836_ -1
     x49 c_u_x5829_ -1
     x50 c_e_x4691_ -1
     x50 c_u_x4837_ -1
     x51 c_e_x4691_ -1
     x51 c_u_x4849_ -1
     x51 c_u_x5595_ -1
     x51 c_u_x5666_ -1
     x51 c_u_x5710_ -1
     x52 c_e_x4691_ -1
     x52 c_u_x4850_ -1
     x52 c_u_x5543_ -1
     x52 c_u_x5710_ -1
     x52 c_u_x5798_ -1
     x53 c_e_x4691_ -1
     x53 c_u_x4851_ -1
     x53 c_u_x5543_ -1
     x53 c_u_x5629_ -1
     x53 c_u_x5657_ -1
     x54 c_e_x4691_ -1
     x54 c_u_x4852_ -1
     x55 c_e_x4691_ -1
     x55 c_u_x4863_ -1
     x55 c_u_x5472_ -1
     x55 c_u_x5478_ -1
     x55 c_u_x5696_ -1
     x55 c_u_x5809_ -1
     x56 c_e_x4691_ -1
     x56 c_u_x4864_ -1
     x56 c_u_x5521_ -1
     x56 c_u_x5623_ -1
     x57 c_e_x4691_ -1
     x57 c_u_x4865_ -1
     x57 c_u_x5484_ -1
     x57 c_u_x5521_ -1
     x57 c_u_x5689_ -1
     x57 c_u_x5776_ -1
     x57 c_u_x5798_ -1
     x58 c_e_x4691_ -1
     x58 c_u_x4866_ -1
     x58 c_u_x5484_ -1
     x58 c_u_x5510_ -1
     x58 c_u_x5629_ -1
     x59 c_e_x4691_ -1
     x59 c_u_x4867_ -1
     x59 c_u_x5510_ -1
     x59 c_u_x5553_ -1
     x60 c_e_x4691_ -1
     x60 c_u_x4868_ -1
     x60 c_u_x5544_ -1
     x60 c_u_x5553_ -1
     x61 c_e_x4691_ -1
     x61 c_u_x4881_ -1
     x61 c_u_x5464_ -1
     x61 c_u_x5472_ -1
     x61 c_u_x5478_ -1
     x61 c_u_x5632_ -1
     x61 c_u_x5649_ -1
     x61 c_u_x5802_ -1
     x61 c_u_x5809_ -1
     x62 c_e_x4691_ -1
     x62 c_u_x4882_ -1
     x62 c_u_x5569_ -1
     x62 c_u_x5623_ -1
     x62 c_u_x5632_ -1
     x62 c_u_x5730_ -1
     x63 c_e_x4691_ -1
     x63 c_u_x4883_ -1
     x63 c_u_x5498_ -1
     x63 c_u_x5499_ -1
     x63 c_u_x5569_ -1
     x63 c_u_x5667_ -1
     x63 c_u_x5689_ -1
     x63 c_u_x5731_ -1
     x63 c_u_x5776_ -1
     x64 c_e_x4691_ -1
     x64 c_u_x4884_ -1
     x64 c_u_x5443_ -1
     x64 c_u_x5499_ -1
     x64 c_u_x5599_ -1
     x65 c_e_x4691_ -1
     x65 c_u_x4885_ -1
     x65 c_u_x5599_ -1
     x65 c_u_x5762_ -1
     x65 c_u_x5783_ -1
     x66 c_e_x4691_ -1
     x66 c_u_x4886_ -1
     x66 c_u_x5544_ -1
     x66 c_u_x5608_ -1
     x66 c_u_x5762_ -1
     x67 c_e_x4691_ -1
     x67 c_u_x4910_ -1
     x67 c_u_x5578_ -1
     x67 c_u_x5701_ -1
     x67 c_u_x5730_ -1
     x67 c_u_x5815_ -1
     x68 c_e_x4691_ -1
     x68 c_u_x4911_ -1
     x68 c_u_x5450_ -1
     x68 c_u_x5498_ -1
     x68 c_u_x5701_ -1
     x68 c_u_x5731_ -1
     x68 c_u_x5828_ -1
     x69 c_e_x4691_ -1
     x69 c_u_x4912_ -1
     x69 c_u_x5443_ -1
     x69 c_u_x5449_ -1
     x69 c_u_x5450_ -1
     x69 c_u_x5600_ -1
     x69 c_u_x5799_ -1
     x70 c_e_x4691_ -1
     x70 c_u_x4913_ -1
     x70 c_u_x5600_ -1
     x70 c_u_x5603_ -1
     x70 c_u_x5660_ -1
     x71 c_e_x4691_ -1
     x71 c_u_x4939_ -1
     x71 c_u_x5495_ -1
     x71 c_u_x5594_ -1
     x71 c_u_x5620_ -1
     x71 c_u_x5828_ -1
     x72 c_e_x4691_ -1
     x72 c_u_x4940_ -1
     x72 c_u_x5437_ -1
     x72 c_u_x5449_ -1
     x72 c_u_x5594_ -1
     x72 c_u_x5648_ -1
     x72 c_u_x5719_ -1
     x72 c_u_x5799_ -1
     x72 c_u_x5836_ -1
     x73 c_e_x4692_ -1
     x73 c_u_x4850_ -1
     x73 c_u_x5543_ -1
     x73 c_u_x5710_ -1
     x73 c_u_x5798_ -1
     x74 c_e_x4692_ -1
     x74 c_u_x4851_ -1
     x74 c_u_x5543_ -1
     x74 c_u_x5629_ -1
     x74 c_u_x5657_ -1
     x75 c_e_x4692_ -1
     x75 c_u_x4864_ -1
     x75 c_u_x5521_ -1
     x75 c_u_x5623_ -1
     x76 c_e_x4692_ -1
     x76 c_u_x4865_ -1
     x76 c_u_x5484_ -1
     x76 c_u_x5521_ -1
     x76 c_u_x5689_ -1
     x76 c_u_x5776_ -1
     x76 c_u_x5798_ -1
     x77 c_e_x4692_ -1
     x77 c_u_x4866_ -1
     x77 c_u_x5484_ -1
     x77 c_u_x5510_ -1
     x77 c_u_x5629_ -1
     x78 c_e_x4692_ -1
     x78 c_u_x4867_ -1
     x78 c_u_x5510_ -1
     x78 c_u_x5553_ -1
     x78 c_u_x5783_ -1
     x79 c_e_x4692_ -1
     x79 c_u_x4881_ -1
     x79 c_u_x5464_ -1
     x79 c_u_x5472_ -1
     x79 c_u_x5478_ -1
     x79 c_u_x5632_ -1
     x79 c_u_x5649_ -1
     x79 c_u_x5802_ -1
     x79 c_u_x5809_ -1
     x80 c_e_x4692_ -1
     x80 c_u_x4882_ -1
     x80 c_u_x5569_ -1
     x80 c_u_x5623_ -1
     x80 c_u_x5632_ -1
     x80 c_u_x5730_ -1
     x81 c_e_x4692_ -1
     x81 c_u_x4883_ -1
     x81 c_u_x5498_ -1
     x81 c_u_x5499_ -1
     x81 c_u_x5569_ -1
     x81 c_u_x5667_ -1
     x81 c_u_x5689_ -1
     x81 c_u_x5731_ -1
     x81 c_u_x5776_ -1
     x82 c_e_x4692_ -1
     x82 c_u_x4884_ -1
     x82 c_u_x5443_ -1
     x82 c_u_x5499_ -1
     x82 c_u_x5599_ -1
     x83 c_e_x4692_ -1
     x83 c_u_x4885_ -1
     x83 c_u_x5599_ -1
     x83 c_u_x5762_ -1
     x83 c_u_x5783_ -1
     x84 c_e_x4692_ -1
     x84 c_u_x4886_ -1
     x84 c_u_x5544_ -1
     x84 c_u_x5608_ -1
     x84 c_u_x5762_ -1
     x85 c_e_x4692_ -1
     x85 c_u_x4909_ -1
     x85 c_u_x5451_ -1
     x85 c_u_x5520_ -1
     x85 c_u_x5578_ -1
     x85 c_u_x5649_ -1
     x86 c_e_x4692_ -1
     x86 c_u_x4910_ -1
     x86 c_u_x5578_ -1
     x86 c_u_x5701_ -1
     x86 c_u_x5730_ -1
     x86 c_u_x5815_ -1
     x87 c_e_x4692_ -1
     x87 c_u_x4911_ -1
     x87 c_u_x5450_ -1
     x87 c_u_x5498_ -1
     x87 c_u_x5701_ -1
     x87 c_u_x5731_ -1
     x87 c_u_x5828_ -1
     x88 c_e_x4692_ -1
     x88 c_u_x4912_ -1
     x88 c_u_x5443_ -1
     x88 c_u_x5449_ -1
     x88 c_u_x5450_ -1
     x88 c_u_x5600_ -1
     x88 c_u_x5799_ -1
     x89 c_e_x4692_ -1
     x89 c_u_x4913_ -1
     x89 c_u_x5600_ -1
     x89 c_u_x5603_ -1
     x89 c_u_x5660_ -1
     x90 c_e_x4692_ -1
     x90 c_u_x4914_ -1
     x90 c_u_x5562_ -1
     x91 c_e_x4692_ -1
     x91 c_u_x4938_ -1
     x91 c_u_x5620_ -1
     x91 c_u_x5815_ -1
     x91 c_u_x5819_ -1
     x92 c_e_x4692_ -1
     x92 c_u_x4939_ -1
     x92 c_u_x5495_ -1
     x92 c_u_x5594_ -1
     x92 c_u_x5620_ -1
     x92 c_u_x5828_ -1
     x93 c_e_x4692_ -1
     x93 c_u_x4940_ -1
     x93 c_u_x5437_ -1
     x93 c_u_x5449_ -1
     x93 c_u_x5594_ -1
     x93 c_u_x5648_ -1
     x93 c_u_x5719_ -1
     x93 c_u_x5799_ -1
     x93 c_u_x5836_ -1
     x94 c_e_x4692_ -1
     x94 c_u_x4941_ -1
     x94 c_u_x5603_ -1
     x94 c_u_x5648_ -1
     x94 c_u_x5717_ -1
     x94 c_u_x5719_ -1
     x94 c_u_x5825_ -1
     x94 c_u_x5836_ -1
     x95 c_e_x4692_ -1
     x95 c_u_x4970_ -1
     x95 c_u_x5495_ -1
     x95 c_u_x5668_ -1
     x95 c_u_x5718_ -1
     x95 c_u_x5752_ -1
     x96 c_e_x4692_ -1
     x96 c_u_x4971_ -1
     x96 c_u_x5437_ -1
     x96 c_u_x5438_ -1
     x96 c_u_x5752_ -1
     x96 c_u_x5788_ -1
     x97 c_e_x4693_ -1
     x97 c_u_x4865_ -1
     x97 c_u_x5484_ -1
     x97 c_u_x5521_ -1
     x97 c_u_x5689_ -1
     x97 c_u_x5776_ -1
     x98 c_e_x4693_ -1
     x98 c_u_x4866_ -1
     x98 c_u_x5484_ -1
     x98 c_u_x5510_ -1
     x98 c_u_x5629_ -1
     x99 c_e_x4693_ -1
     x99 c_u_x4882_ -1
     x99 c_u_x5569_ -1
     x99 c_u_x5623_ -1
     x99 c_u_x5632_ -1
     x99 c_u_x5730_ -1
     x100 c_e_x4693_ -1
     x100 c_u_x4883_ -1
     x100 c_u_x5498_ -1
     x100 c_u_x5499_ -1
     x100 c_u_x5569_ -1
     x100 c_u_x5667_ -1
     x100 c_u_x5689_ -1
     x100 c_u_x5731_ -1
     x100 c_u_x5776_ -1
     x101 c_e_x4693_ -1
     x101 c_u_x4884_ -1
     x101 c_u_x5443_ -1
     x101 c_u_x5499_ -1
     x101 c_u_x5599_ -1
     x102 c_e_x4693_ -1
     x102 c_u_x4885_ -1
     x102 c_u_x5599_ -1
     x102 c_u_x5762_ -1
     x102 c_u_x5783_ -1
     x103 c_e_x4693_ -1
     x103 c_u_x4909_ -1
     x103 c_u_x5451_ -1
     x103 c_u_x5520_ -1
     x103 c_u_x5578_ -1
     x103 c_u_x5649_ -1
     x104 c_e_x4693_ -1
     x104 c_u_x4910_ -1
     x104 c_u_x5578_ -1
     x104 c_u_x5701_ -1
     x104 c_u_x5730_ -1
     x104 c_u_x5815_ -1
     x105 c_e_x4693_ -1
     x105 c_u_x4911_ -1
     x105 c_u_x5450_ -1
     x105 c_u_x5498_ -1
     x105 c_u_x5701_ -1
     x105 c_u_x5731_ -1
     x105 c_u_x5828_ -1
     x106 c_e_x4693_ -1
     x106 c_u_x4912_ -1
     x106 c_u_x5443_ -1
     x106 c_u_x5449_ -1
     x106 c_u_x5450_ -1
     x106 c_u_x5600_ -1
     x106 c_u_x5799_ -1
     x107 c_e_x4693_ -1
     x107 c_u_x4913_ -1
     x107 c_u_x5600_ -1
     x107 c_u_x5603_ -1
     x107 c_u_x5660_ -1
     x108 c_e_x4693_ -1
     x108 c_u_x4914_ -1
     x108 c_u_x5562_ -1
     x109 c_e_x4693_ -1
     x109 c_u_x4937_ -1
     x109 c_u_x5451_ -1
     x109 c_u_x5456_ -1
     x109 c_u_x5652_ -1
     x110 c_e_x4693_ -1
     x110 c_u_x4938_ -1
     x110 c_u_x5620_ -1
     x110 c_u_x5815_ -1
     x110 c_u_x5819_ -1
     x111 c_e_x4693_ -1
     x111 c_u_x4939_ -1
     x111 c_u_x5495_ -1
     x111 c_u_x5594_ -1
     x111 c_u_x5620_ -1
     x111 c_u_x5828_ -1
     x112 c_e_x4693_ -1
     x112 c_u_x4940_ -1
     x112 c_u_x5437_ -1
     x112 c_u_x5449_ -1
     x112 c_u_x5594_ -1
     x112 c_u_x5648_ -1
     x112 c_u_x5719_ -1
     x112 c_u_x5799_ -1
     x112 c_u_x5836_ -1
     x113 c_e_x4693_ -1
     x113 c_u_x4941_ -1
     x113 c_u_x5603_ -1
     x113 c_u_x5648_ -1
     x113 c_u_x5717_ -1
     x113 c_u_x5825_ -1
     x113 c_u_x5836_ -1
     x114 c_e_x4693_ -1
     x114 c_u_x4942_ -1
     x114 c_u_x5562_ -1
     x114 c_u_x5626_ -1
     x114 c_u_x5717_ -1
     x115 c_e_x4693_ -1
     x115 c_u_x4969_ -1
     x115 c_u_x5446_ -1
     x115 c_u_x5718_ -1
     x115 c_u_x5761_ -1
     x115 c_u_x5819_ -1
     x115 c_u_x5820_ -1
     x116 c_e_x4693_ -1
     x116 c_u_x4970_ -1
     x116 c_u_x5495_ -1
     x116 c_u_x5668_ -1
     x116 c_u_x5718_ -1
     x116 c_u_x5752_ -1
     x117 c_e_x4693_ -1
     x117 c_u_x4971_ -1
     x117 c_u_x5437_ -1
     x117 c_u_x5438_ -1
     x117 c_u_x5752_ -1
     x117 c_u_x5788_ -1
     x118 c_e_x4693_ -1
     x118 c_u_x4972_ -1
     x118 c_u_x5438_ -1
     x118 c_u_x5515_ -1
     x118 c_u_x5581_ -1
     x118 c_u_x5825_ -1
     x119 c_e_x4693_ -1
     x119 c_u_x5001_ -1
     x119 c_u_x5461_ -1
     x119 c_u_x5522_ -1
     x119 c_u_x5668_ -1
     x119 c_u_x5795_ -1
     x120 c_e_x4693_ -1
     x120 c_u_x5002_ -1
     x120 c_u_x5633_ -1
     x120 c_u_x5739_ -1
     x120 c_u_x5788_ -1
     x120 c_u_x5795_ -1
     x121 c_e_x4693_ -1
     x121 c_u_x4968_ -1
     x121 c_u_x5534_ -1
     x121 c_u_x5577_ -1
     x121 c_u_x5761_ -1
     x121 c_u_x5785_ -1
     x122 c_e_x4695_ -1
     x122 c_u_x4881_ -1
     x122 c_u_x5464_ -1
     x122 c_u_x5472_ -1
     x122 c_u_x5478_ -1
     x122 c_u_x5632_ -1
     x122 c_u_x5649_ -1
     x122 c_u_x5802_ -1
     x122 c_u_x5809_ -1
     x123 c_e_x4695_ -1
     x123 c_u_x4882_ -1
     x123 c_u_x5569_ -1
     x123 c_u_x5623_ -1
     x123 c_u_x5632_ -1
     x123 c_u_x5730_ -1
     x124 c_e_x4695_ -1
     x124 c_u_x4883_ -1
     x124 c_u_x5498_ -1
     x124 c_u_x5499_ -1
     x124 c_u_x5569_ -1
     x124 c_u_x5667_ -1
     x124 c_u_x5689_ -1
     x124 c_u_x5731_ -1
     x124 c_u_x5776_ -1
     x125 c_e_x4695_ -1
     x125 c_u_x4884_ -1
     x125 c_u_x5443_ -1
     x125 c_u_x5499_ -1
     x125 c_u_x5599_ -1
     x126 c_e_x4695_ -1
     x126 c_u_x4908_ -1
     x126 c_u_x5463_ -1
     x126 c_u_x5520_ -1
     x126 c_u_x5585_ -1
     x126 c_u_x5688_ -1
     x127 c_e_x4695_ -1
     x127 c_u_x4909_ -1
     x127 c_u_x5451_ -1
     x127 c_u_x5520_ -1
     x127 c_u_x5578_ -1
     x127 c_u_x5649_ -1
     x128 c_e_x4695_ -1
     x128 c_u_x4910_ -1
     x128 c_u_x5578_ -1
     x128 c_u_x5701_ -1
     x128 c_u_x5730_ -1
     x128 c_u_x5815_ -1
     x129 c_e_x4695_ -1
     x129 c_u_x4911_ -1
     x129 c_u_x5450_ -1
     x129 c_u_x5498_ -1
     x129 c_u_x5701_ -1
     x129 c_u_x5828_ -1
     x130 c_e_x4695_ -1
     x130 c_u_x4912_ -1
     x130 c_u_x5443_ -1
     x130 c_u_x5449_ -1
     x130 c_u_x5450_ -1
     x130 c_u_x5600_ -1
     x130 c_u_x5799_ -1
     x131 c_e_x4695_ -1
     x131 c_u_x4913_ -1
     x131 c_u_x5600_ -1
     x131 c_u_x5603_ -1
     x131 c_u_x5660_ -1
     x132 c_e_x4695_ -1
     x132 c_u_x4936_ -1
     x132 c_u_x5456_ -1
     x132 c_u_x5585_ -1
     x132 c_u_x5643_ -1
     x132 c_u_x5684_ -1
     x133 c_e_x4695_ -1
     x133 c_u_x4937_ -1
     x133 c_u_x5451_ -1
     x133 c_u_x5456_ -1
     x133 c_u_x5652_ -1
     x134 c_e_x4695_ -1
     x134 c_u_x4938_ -1
     x134 c_u_x5620_ -1
     x134 c_u_x5815_ -1
     x134 c_u_x5819_ -1
     x135 c_e_x4695_ -1
     x135 c_u_x4939_ -1
     x135 c_u_x5495_ -1
     x135 c_u_x5594_ -1
     x135 c_u_x5620_ -1
     x135 c_u_x5828_ -1
     x136 c_e_x4695_ -1
     x136 c_u_x4940_ -1
     x136 c_u_x5437_ -1
     x136 c_u_x5449_ -1
     x136 c_u_x5594_ -1
     x136 c_u_x5648_ -1
     x136 c_u_x5719_ -1
     x136 c_u_x5799_ -1
     x136 c_u_x5836_ -1
     x137 c_e_x4695_ -1
     x137 c_u_x4941_ -1
     x137 c_u_x5603_ -1
     x137 c_u_x5648_ -1
     x137 c_u_x5717_ -1
     x137 c_u_x5825_ -1
     x137 c_u_x5836_ -1
     x138 c_e_x4695_ -1
     x138 c_u_x4966_ -1
     x138 c_u_x5534_ -1
     x138 c_u_x5656_ -1
     x138 c_u_x5684_ -1
     x138 c_u_x5801_ -1
     x139 c_e_x4695_ -1
     x139 c_u_x4968_ -1
     x139 c_u_x5534_ -1
     x139 c_u_x5652_ -1
     x139 c_u_x5761_ -1
     x139 c_u_x5785_ -1
     x140 c_e_x4695_ -1
     x140 c_u_x4969_ -1
     x140 c_u_x5446_ -1
     x140 c_u_x5718_ -1
     x140 c_u_x5761_ -1
     x140 c_u_x5819_ -1
     x140 c_u_x5820_ -1
     x141 c_e_x4695_ -1
     x141 c_u_x4970_ -1
     x141 c_u_x5495_ -1
     x141 c_u_x5668_ -1
     x141 c_u_x5718_ -1
     x141 c_u_x5752_ -1
     x142 c_e_x4695_ -1
     x142 c_u_x4971_ -1
     x142 c_u_x5437_ -1
     x142 c_u_x5438_ -1
     x142 c_u_x5752_ -1
     x142 c_u_x5788_ -1
     x143 c_e_x4695_ -1
     x143 c_u_x4972_ -1
     x143 c_u_x5438_ -1
     x143 c_u_x5515_ -1
     x143 c_u_x5581_ -1
     x143 c_u_x5825_ -1
     x144 c_e_x4695_ -1
     x144 c_u_x4998_ -1
     x144 c_u_x5468_ -1
     x144 c_u_x5782_ -1
     x144 c_u_x5831_ -1
     x145 c_e_x4695_ -1
     x145 c_u_x5000_ -1
     x145 c_u_x5446_ -1
     x145 c_u_x5461_ -1
     x145 c_u_x5571_ -1
     x145 c_u_x5577_ -1
     x146 c_e_x4695_ -1
     x146 c_u_x5001_ -1
     x146 c_u_x5461_ -1
     x146 c_u_x5522_ -1
     x146 c_u_x5668_ -1
     x147 c_e_x4695_ -1
     x147 c_u_x5002_ -1
     x147 c_u_x5633_ -1
     x147 c_u_x5739_ -1
     x147 c_u_x5788_ -1
     x147 c_u_x5795_ -1
     x148 c_e_x4695_ -1
     x148 c_u_x4968_ -1
     x148 c_u_x5534_ -1
     x148 c_u_x5577_ -1
     x148 c_u_x5761_ -1
     x148 c_u_x5785_ -1
     x149 c_e_x4697_ -1
     x149 c_u_x4881_ -1
     x149 c_u_x5464_ -1
     x149 c_u_x5472_ -1
     x149 c_u_x5632_ -1
     x149 c_u_x5649_ -1
     x149 c_u_x5802_ -1
     x150 c_e_x4697_ -1
     x150 c_u_x4882_ -1
     x150 c_u_x5569_ -1
     x150 c_u_x5623_ -1
     x150 c_u_x5632_ -1
     x150 c_u_x5667_ -1
     x150 c_u_x5730_ -1
     x151 c_e_x4697_ -1
     x151 c_u_x4908_ -1
     x151 c_u_x5463_ -1
     x151 c_u_x5520_ -1
     x151 c_u_x5585_ -1
     x151 c_u_x5688_ -1
     x152 c_e_x4697_ -1
     x152 c_u_x4909_ -1
     x152 c_u_x5451_ -1
     x152 c_u_x5520_ -1
     x152 c_u_x5578_ -1
     x152 c_u_x5649_ -1
     x152 c_u_x5802_ -1
     x153 c_e_x4697_ -1
     x153 c_u_x4910_ -1
     x153 c_u_x5578_ -1
     x153 c_u_x5701_ -1
     x153 c_u_x5730_ -1
     x153 c_u_x5815_ -1
     x154 c_e_x4697_ -1
     x154 c_u_x4911_ -1
     x154 c_u_x5450_ -1
     x154 c_u_x5498_ -1
     x154 c_u_x5701_ -1
     x154 c_u_x5731_ -1
     x154 c_u_x5828_ -1
     x155 c_e_x4697_ -1
     x155 c_u_x4934_ -1
     x155 c_u_x5583_ -1
     x155 c_u_x5597_ -1
     x155 c_u_x5643_ -1
     x156 c_e_x4697_ -1
     x156 c_u_x4936_ -1
     x156 c_u_x5456_ -1
     x156 c_u_x5585_ -1
     x156 c_u_x5643_ -1
     x156 c_u_x5684_ -1
     x157 c_e_x4697_ -1
     x157 c_u_x4937_ -1
     x157 c_u_x5451_ -1
     x157 c_u_x5456_ -1
     x157 c_u_x5652_ -1
     x158 c_e_x4697_ -1
     x158 c_u_x4938_ -1
     x158 c_u_x5620_ -1
     x158 c_u_x5815_ -1
     x158 c_u_x5819_ -1
     x158 c_u_x5820_ -1
     x159 c_e_x4697_ -1
     x159 c_u_x4939_ -1
     x159 c_u_x5495_ -1
     x159 c_u_x5594_ -1
     x159 c_u_x5620_ -1
     x159 c_u_x5828_ -1
     x160 c_e_x4697_ -1
     x160 c_u_x4940_ -1
     x160 c_u_x5437_ -1
     x160 c_u_x5449_ -1
     x160 c_u_x5594_ -1
     x160 c_u_x5648_ -1
     x160 c_u_x5719_ -1
     x160 c_u_x5799_ -1
     x160 c_u_x5836_ -1
     x161 c_e_x4697_ -1
     x161 c_u_x4964_ -1
     x161 c_u_x5597_ -1
     x161 c_u_x5682_ -1
     x161 c_u_x5801_ -1
     x162 c_e_x4697_ -1
     x162 c_u_x4966_ -1
     x162 c_u_x5534_ -1
     x162 c_u_x5656_ -1
     x162 c_u_x5684_ -1
     x162 c_u_x5801_ -1
     x163 c_e_x4697_ -1
     x163 c_u_x4968_ -1
     x163 c_u_x5534_ -1
     x163 c_u_x5652_ -1
     x163 c_u_x5761_ -1
     x163 c_u_x5785_ -1
     x164 c_e_x4697_ -1
     x164 c_u_x4969_ -1
     x164 c_u_x5446_ -1
     x164 c_u_x5718_ -1
     x164 c_u_x5761_ -1
     x164 c_u_x5819_ -1
     x164 c_u_x5820_ -1
     x165 c_e_x4697_ -1
     x165 c_u_x4970_ -1
     x165 c_u_x5495_ -1
     x165 c_u_x5668_ -1
     x165 c_u_x5718_ -1
     x165 c_u_x5752_ -1
     x166 c_e_x4697_ -1
     x166 c_u_x4971_ -1
     x166 c_u_x5437_ -1
     x166 c_u_x5438_ -1
     x166 c_u_x5752_ -1
     x166 c_u_x5788_ -1
     x167 c_e_x4697_ -1
     x167 c_u_x4996_ -1
     x167 c_u_x5550_ -1
     x167 c_u_x5656_ -1
     x167 c_u_x5736_ -1
     x167 c_u_x5782_ -1
     x168 c_e_x4697_ -1
     x168 c_u_x4998_ -1
     x168 c_u_x5468_ -1
     x168 c_u_x5782_ -1
     x168 c_u_x5831_ -1
     x169 c_e_x4697_ -1
     x169 c_u_x5000_ -1
     x169 c_u_x5446_ -1
     x169 c_u_x5461_ -1
     x169 c_u_x5571_ -1
     x169 c_u_x5577_ -1
     x170 c_e_x4697_ -1
     x170 c_u_x5001_ -1
     x170 c_u_x5461_ -1
     x170 c_u_x5522_ -1
     x170 c_u_x5668_ -1
     x171 c_e_x4697_ -1
     x171 c_u_x5028_ -1
     x171 c_u_x5468_ -1
     x171 c_u_x5503_ -1
     x171 c_u_x5568_ -1
     x171 c_u_x5790_ -1
     x172 c_e_x4697_ -1
     x172 c_u_x5030_ -1
     x172 c_u_x5503_ -1
     x172 c_u_x5552_ -1
     x172 c_u_x5571_ -1
     x172 c_u_x5727_ -1
     x172 c_u_x5754_ -1
     x172 c_u_x5792_ -1
     x173 c_e_x4697_ -1
     x173 c_u_x4968_ -1
     x173 c_u_x5534_ -1
     x173 c_u_x5577_ -1
     x173 c_u_x5761_ -1
     x173 c_u_x5785_ -1
     x174 c_e_x4699_ -1
     x174 c_u_x4906_ -1
     x174 c_u_x5463_ -1
     x174 c_u_x5497_ -1
     x174 c_u_x5573_ -1
     x174 c_u_x5583_ -1
     x174 c_u_x5587_ -1
     x175 c_e_x4699_ -1
     x175 c_u_x4908_ -1
     x175 c_u_x5463_ -1
     x175 c_u_x5520_ -1
     x175 c_u_x5585_ -1
     x175 c_u_x5688_ -1
     x176 c_e_x4699_ -1
     x176 c_u_x4909_ -1
     x176 c_u_x5451_ -1
     x176 c_u_x5520_ -1
     x176 c_u_x5578_ -1
     x176 c_u_x5649_ -1
     x176 c_u_x5802_ -1
     x177 c_e_x4699_ -1
     x177 c_u_x4910_ -1
     x177 c_u_x5578_ -1
     x177 c_u_x5701_ -1
     x177 c_u_x5730_ -1
     x177 c_u_x5815_ -1
     x178 c_e_x4699_ -1
     x178 c_u_x4934_ -1
     x178 c_u_x5583_ -1
     x178 c_u_x5597_ -1
     x178 c_u_x5643_ -1
     x179 c_e_x4699_ -1
     x179 c_u_x4936_ -1
     x179 c_u_x5585_ -1
     x179 c_u_x5643_ -1
     x179 c_u_x5684_ -1
     x180 c_e_x4699_ -1
     x180 c_u_x4937_ -1
     x180 c_u_x5451_ -1
     x180 c_u_x5456_ -1
     x180 c_u_x5652_ -1
     x181 c_e_x4699_ -1
     x181 c_u_x4938_ -1
     x181 c_u_x5620_ -1
     x181 c_u_x5815_ -1
     x181 c_u_x5819_ -1
     x181 c_u_x5820_ -1
     x182 c_e_x4699_ -1
     x182 c_u_x4939_ -1
     x182 c_u_x5495_ -1
     x182 c_u_x5594_ -1
     x182 c_u_x5620_ -1
     x182 c_u_x5828_ -1
     x183 c_e_x4699_ -1
     x183 c_u_x4962_ -1
     x183 c_u_x5475_ -1
     x183 c_u_x5767_ -1
     x183 c_u_x5806_ -1
     x184 c_e_x4699_ -1
     x184 c_u_x4964_ -1
     x184 c_u_x5597_ -1
     x184 c_u_x5682_ -1
     x184 c_u_x5801_ -1
     x185 c_e_x4699_ -1
     x185 c_u_x4966_ -1
     x185 c_u_x5534_ -1
     x185 c_u_x5656_ -1
     x185 c_u_x5684_ -1
     x185 c_u_x5785_ -1
     x185 c_u_x5801_ -1
     x186 c_e_x4699_ -1
     x186 c_u_x4968_ -1
     x186 c_u_x5534_ -1
     x186 c_u_x5652_ -1
     x186 c_u_x5761_ -1
     x186 c_u_x5785_ -1
     x187 c_e_x4699_ -1
     x187 c_u_x4969_ -1
     x187 c_u_x5446_ -1
     x187 c_u_x5718_ -1
     x187 c_u_x5761_ -1
     x187 c_u_x5819_ -1
     x187 c_u_x5820_ -1
     x188 c_e_x4699_ -1
     x188 c_u_x4970_ -1
     x188 c_u_x5495_ -1
     x188 c_u_x5668_ -1
     x188 c_u_x5718_ -1
     x188 c_u_x5752_ -1
     x189 c_e_x4699_ -1
     x189 c_u_x4994_ -1
     x189 c_u_x5492_ -1
     x189 c_u_x5512_ -1
     x189 c_u_x5564_ -1
     x189 c_u_x5651_ -1
     x189 c_u_x5682_ -1
     x189 c_u_x5736_ -1
     x190 c_e_x4699_ -1
     x190 c_u_x4996_ -1
     x190 c_u_x5550_ -1
     x190 c_u_x5656_ -1
     x190 c_u_x5736_ -1
     x190 c_u_x5782_ -1
     x191 c_e_x4699_ -1
     x191 c_u_x4998_ -1
     x191 c_u_x5468_ -1
     x191 c_u_x5782_ -1
     x191 c_u_x5831_ -1
     x192 c_e_x4699_ -1
     x192 c_u_x5000_ -1
     x192 c_u_x5446_ -1
     x192 c_u_x5461_ -1
     x192 c_u_x5571_ -1
     x192 c_u_x5577_ -1
     x193 c_e_x4699_ -1
     x193 c_u_x5001_ -1
     x193 c_u_x5461_ -1
     x193 c_u_x5522_ -1
     x193 c_u_x5668_ -1
     x193 c_u_x5795_ -1
     x194 c_e_x4699_ -1
     x194 c_u_x5024_ -1
     x194 c_u_x5453_ -1
     x194 c_u_x5492_ -1
     x194 c_u_x5512_ -1
     x194 c_u_x5593_ -1
     x194 c_u_x5605_ -1
     x194 c_u_x5651_ -1
     x195 c_e_x4699_ -1
     x195 c_u_x5026_ -1
     x195 c_u_x5453_ -1
     x195 c_u_x5550_ -1
     x195 c_u_x5686_ -1
     x195 c_u_x5790_ -1
     x196 c_e_x4699_ -1
     x196 c_u_x5028_ -1
     x196 c_u_x5468_ -1
     x196 c_u_x5503_ -1
     x196 c_u_x5568_ -1
     x196 c_u_x5727_ -1
     x196 c_u_x5790_ -1
     x197 c_e_x4699_ -1
     x197 c_u_x5030_ -1
     x197 c_u_x5503_ -1
     x197 c_u_x5552_ -1
     x197 c_u_x5571_ -1
     x197 c_u_x5727_ -1
     x197 c_u_x5754_ -1
     x197 c_u_x5792_ -1
     x198 c_e_x4699_ -1
     x198 c_u_x4968_ -1
     x198 c_u_x5534_ -1
     x198 c_u_x5577_ -1
     x198 c_u_x5761_ -1
     x198 c_u_x5785_ -1
     x198 c_u_x5831_ -1
     x199 c_e_x4701_ -1
     x199 c_u_x4878_ -1
     x199 c_u_x5442_ -1
     x199 c_u_x5497_ -1
     x199 c_u_x5573_ -1
     x199 c_u_x5610_ -1
     x200 c_e_x4701_ -1
     x200 c_u_x4880_ -1
     x200 c_u_x5464_ -1
     x200 c_u_x5602_ -1
     x200 c_u_x5610_ -1
     x200 c_u_x5688_ -1
     x201 c_e_x4701_ -1
     x201 c_u_x4881_ -1
     x201 c_u_x5464_ -1
     x201 c_u_x5472_ -1
     x201 c_u_x5478_ -1
     x201 c_u_x5632_ -1
     x201 c_u_x5649_ -1
     x201 c_u_x5802_ -1
     x202 c_e_x4701_ -1
     x202 c_u_x4904_ -1
     x202 c_u_x5509_ -1
     x202 c_u_x5587_ -1
     x202 c_u_x5693_ -1
     x203 c_e_x4701_ -1
     x203 c_u_x4906_ -1
     x203 c_u_x5463_ -1
     x203 c_u_x5497_ -1
     x203 c_u_x5583_ -1
     x203 c_u_x5587_ -1
     x204 c_e_x4701_ -1
     x204 c_u_x4908_ -1
     x204 c_u_x5463_ -1
     x204 c_u_x5520_ -1
     x204 c_u_x5585_ -1
     x204 c_u_x5688_ -1
     x205 c_e_x4701_ -1
     x205 c_u_x4909_ -1
     x205 c_u_x5451_ -1
     x205 c_u_x5520_ -1
     x205 c_u_x5578_ -1
     x205 c_u_x5649_ -1
     x205 c_u_x5802_ -1
     x206 c_e_x4701_ -1
     x206 c_u_x4910_ -1
     x206 c_u_x5578_ -1
     x206 c_u_x5701_ -1
     x206 c_u_x5730_ -1
     x206 c_u_x5815_ -1
     x207 c_e_x4701_ -1
     x207 c_u_x4930_ -1
     x207 c_u_x5591_ -1
     x207 c_u_x5662_ -1
     x207 c_u_x5665_ -1
     x208 c_e_x4701_ -1
     x208 c_u_x4932_ -1
     x208 c_u_x5662_ -1
     x209 c_e_x4701_ -1
     x209 c_u_x4934_ -1
     x209 c_u_x5583_ -1
     x209 c_u_x5597_ -1
     x209 c_u_x5643_ -1
     x210 c_e_x4701_ -1
     x210 c_u_x4936_ -1
     x210 c_u_x5456_ -1
     x210 c_u_x5585_ -1
     x210 c_u_x5643_ -1
     x210 c_u_x5684_ -1
     x211 c_e_x4701_ -1
     x211 c_u_x4937_ -1
     x211 c_u_x5451_ -1
     x211 c_u_x5456_ -1
     x211 c_u_x5652_ -1
     x212 c_e_x4701_ -1
     x212 c_u_x4938_ -1
     x212 c_u_x5620_ -1
     x212 c_u_x5815_ -1
     x212 c_u_x5819_ -1
     x212 c_u_x5820_ -1
     x213 c_e_x4701_ -1
     x213 c_u_x4960_ -1
     x213 c_u_x5475_ -1
     x213 c_u_x5665_ -1
     x213 c_u_x5767_ -1
     x214 c_e_x4701_ -1
     x214 c_u_x4962_ -1
     x214 c_u_x5475_ -1
     x214 c_u_x5767_ -1
     x214 c_u_x5806_ -1
     x215 c_e_x4701_ -1
     x215 c_u_x4964_ -1
     x215 c_u_x5597_ -1
     x215 c_u_x5682_ -1
     x215 c_u_x5801_ -1
     x216 c_e_x4701_ -1
     x216 c_u_x4966_ -1
     x216 c_u_x5534_ -1
     x216 c_u_x5656_ -1
     x216 c_u_x5684_ -1
     x216 c_u_x5785_ -1
     x216 c_u_x5801_ -1
     x217 c_e_x4701_ -1
     x217 c_u_x4968_ -1
     x217 c_u_x5534_ -1
     x217 c_u_x5652_ -1
     x217 c_u_x5761_ -1
     x217 c_u_x5785_ -1
     x218 c_e_x4701_ -1
     x218 c_u_x4969_ -1
     x218 c_u_x5446_ -1
     x218 c_u_x5718_ -1
     x218 c_u_x5761_ -1
     x218 c_u_x5819_ -1
     x218 c_u_x5820_ -1
     x219 c_e_x4701_ -1
     x219 c_u_x4992_ -1
     x219 c_u_x5542_ -1
     x219 c_u_x5564_ -1
     x219 c_u_x5787_ -1
     x219 c_u_x5806_ -1
     x220 c_e_x4701_ -1
     x220 c_u_x4994_ -1
     x220 c_u_x5492_ -1
     x220 c_u_x5512_ -1
     x220 c_u_x5564_ -1
     x220 c_u_x5682_ -1
     x220 c_u_x5736_ -1
     x221 c_e_x4701_ -1
     x221 c_u_x4996_ -1
     x221 c_u_x5550_ -1
     x221 c_u_x5656_ -1
     x221 c_u_x5736_ -1
     x221 c_u_x5782_ -1
     x222 c_e_x4701_ -1
     x222 c_u_x4998_ -1
     x222 c_u_x5468_ -1
     x222 c_u_x5782_ -1
     x222 c_u_x5831_ -1
     x223 c_e_x4701_ -1
     x223 c_u_x5000_ -1
     x223 c_u_x5446_ -1
     x223 c_u_x5461_ -1
     x223 c_u_x5571_ -1
     x223 c_u_x5577_ -1
     x224 c_e_x4701_ -1
     x224 c_u_x5024_ -1
     x224 c_u_x5453_ -1
     x224 c_u_x5492_ -1
     x224 c_u_x5593_ -1
     x224 c_u_x5605_ -1
     x224 c_u_x5651_ -1
     x225 c_e_x4701_ -1
     x225 c_u_x5026_ -1
     x225 c_u_x5453_ -1
     x225 c_u_x5550_ -1
     x225 c_u_x5686_ -1
     x225 c_u_x5790_ -1
     x226 c_e_x4701_ -1
     x226 c_u_x4968_ -1
     x226 c_u_x5534_ -1
     x226 c_u_x5577_ -1
     x226 c_u_x5761_ -1
     x226 c_u_x5785_ -1
     x227 c_e_x4703_ -1
     x227 c_u_x4874_ -1
     x227 c_u_x5639_ -1
     x227 c_u_x5647_ -1
     x227 c_u_x5705_ -1
     x227 c_u_x5775_ -1
     x228 c_e_x4703_ -1
     x228 c_u_x4876_ -1
     x228 c_u_x5442_ -1
     x228 c_u_x5693_ -1
     x228 c_u_x5723_ -1
     x229 c_e_x4703_ -1
     x229 c_u_x4878_ -1
     x229 c_u_x5442_ -1
     x229 c_u_x5497_ -1
     x229 c_u_x5573_ -1
     x229 c_u_x5610_ -1
     x230 c_e_x4703_ -1
     x230 c_u_x4880_ -1
     x230 c_u_x5464_ -1
     x230 c_u_x5602_ -1
     x230 c_u_x5610_ -1
     x230 c_u_x5688_ -1
     x231 c_e_x4703_ -1
     x231 c_u_x4902_ -1
     x231 c_u_x5509_ -1
     x231 c_u_x5647_ -1
     x232 c_e_x4703_ -1
     x232 c_u_x4904_ -1
     x232 c_u_x5509_ -1
     x232 c_u_x5587_ -1
     x232 c_u_x5693_ -1
     x233 c_e_x4703_ -1
     x233 c_u_x4906_ -1
     x233 c_u_x5463_ -1
     x233 c_u_x5497_ -1
     x233 c_u_x5583_ -1
     x233 c_u_x5587_ -1
     x234 c_e_x4703_ -1
     x234 c_u_x4908_ -1
     x234 c_u_x5463_ -1
     x234 c_u_x5520_ -1
     x234 c_u_x5585_ -1
     x234 c_u_x5688_ -1
     x235 c_e_x4703_ -1
     x235 c_u_x4909_ -1
     x235 c_u_x5451_ -1
     x235 c_u_x5520_ -1
     x235 c_u_x5578_ -1
     x235 c_u_x5649_ -1
     x235 c_u_x5802_ -1
     x236 c_e_x4703_ -1
     x236 c_u_x4930_ -1
     x236 c_u_x5591_ -1
     x236 c_u_x5662_ -1
     x236 c_u_x5665_ -1
     x237 c_e_x4703_ -1
     x237 c_u_x4932_ -1
     x237 c_u_x5662_ -1
     x238 c_e_x4703_ -1
     x238 c_u_x4934_ -1
     x238 c_u_x5583_ -1
     x238 c_u_x5597_ -1
     x238 c_u_x5643_ -1
     x239 c_e_x4703_ -1
     x239 c_u_x4936_ -1
     x239 c_u_x5456_ -1
     x239 c_u_x5585_ -1
     x239 c_u_x5643_ -1
     x239 c_u_x5684_ -1
     x240 c_e_x4703_ -1
     x240 c_u_x4937_ -1
     x240 c_u_x5451_ -1
     x240 c_u_x5456_ -1
     x240 c_u_x5652_ -1
     x241 c_e_x4703_ -1
     x241 c_u_x4960_ -1
     x241 c_u_x5475_ -1
     x241 c_u_x5665_ -1
     x241 c_u_x5767_ -1
     x242 c_e_x4703_ -1
     x242 c_u_x4962_ -1
     x242 c_u_x5475_ -1
     x242 c_u_x5767_ -1
     x242 c_u_x5806_ -1
     x243 c_e_x4703_ -1
     x243 c_u_x4964_ -1
     x243 c_u_x5597_ -1
     x243 c_u_x5682_ -1
     x243 c_u_x5801_ -1
     x244 c_e_x4703_ -1
     x244 c_u_x4966_ -1
     x244 c_u_x5534_ -1
     x244 c_u_x5656_ -1
     x244 c_u_x5684_ -1
     x244 c_u_x5785_ -1
     x244 c_u_x5801_ -1
     x245 c_e_x4703_ -1
     x245 c_u_x4968_ -1
     x245 c_u_x5534_ -1
     x245 c_u_x5652_ -1
     x245 c_u_x5761_ -1
     x245 c_u_x5785_ -1
     x246 c_e_x4703_ -1
     x246 c_u_x4990_ -1
     x246 c_u_x5729_ -1
     x247 c_e_x4703_ -1
     x247 c_u_x4992_ -1
     x247 c_u_x5542_ -1
     x247 c_u_x5564_ -1
     x247 c_u_x5787_ -1
     x247 c_u_x5806_ -1
     x248 c_e_x4703_ -1
     x248 c_u_x4994_ -1
     x248 c_u_x5492_ -1
     x248 c_u_x5512_ -1
     x248 c_u_x5564_ -1
     x248 c_u_x5651_ -1
     x248 c_u_x5682_ -1
     x248 c_u_x5736_ -1
     x249 c_e_x4703_ -1
     x249 c_u_x4996_ -1
     x249 c_u_x5550_ -1
     x249 c_u_x5656_ -1
     x249 c_u_x5736_ -1
     x249 c_u_x5782_ -1
     x250 c_e_x4703_ -1
     x250 c_u_x4968_ -1
     x250 c_u_x5534_ -1
     x250 c_u_x5577_ -1
     x250 c_u_x5761_ -1
     x250 c_u_x5785_ -1
     x250 c_u_x5831_ -1
     x251 c_e_x4705_ -1
     x251 c_u_x4856_ -1
     x251 c_u_x5628_ -1
     x251 c_u_x5705_ -1
     x252 c_e_x4705_ -1
     x252 c_u_x4858_ -1
     x252 c_u_x5466_ -1
     x252 c_u_x5703_ -1
     x252 c_u_x5723_ -1
     x253 c_e_x4705_ -1
     x253 c_u_x4860_ -1
     x253 c_u_x5448_ -1
     x253 c_u_x5680_ -1
     x253 c_u_x5703_ -1
     x253 c_u_x5725_ -1
     x254 c_e_x4705_ -1
     x254 c_u_x4872_ -1
     x254 c_u_x5483_ -1
     x254 c_u_x5488_ -1
     x254 c_u_x5639_ -1
     x254 c_u_x5824_ -1
     x255 c_e_x4705_ -1
     x255 c_u_x4874_ -1
     x255 c_u_x5639_ -1
     x255 c_u_x5647_ -1
     x255 c_u_x5705_ -1
     x255 c_u_x5775_ -1
     x256 c_e_x4705_ -1
     x256 c_u_x4876_ -1
     x256 c_u_x5442_ -1
     x256 c_u_x5693_ -1
     x256 c_u_x5723_ -1
     x257 c_e_x4705_ -1
     x257 c_u_x4878_ -1
     x257 c_u_x5442_ -1
     x257 c_u_x5497_ -1
     x257 c_u_x5573_ -1
     x257 c_u_x5610_ -1
     x258 c_e_x4705_ -1
     x258 c_u_x4880_ -1
     x258 c_u_x5464_ -1
     x258 c_u_x5602_ -1
     x258 c_u_x5610_ -1
     x258 c_u_x5688_ -1
     x259 c_e_x4705_ -1
     x259 c_u_x4900_ -1
     x259 c_u_x5764_ -1
     x259 c_u_x5824_ -1
     x260 c_e_x4705_ -1
     x260 c_u_x4902_ -1
     x260 c_u_x5509_ -1
     x260 c_u_x5647_ -1
     x261 c_e_x4705_ -1
     x261 c_u_x4904_ -1
     x261 c_u_x5509_ -1
     x261 c_u_x5587_ -1
     x261 c_u_x5693_ -1
     x262 c_e_x4705_ -1
     x262 c_u_x4906_ -1
     x262 c_u_x5463_ -1
     x262 c_u_x5497_ -1
     x262 c_u_x5583_ -1
     x262 c_u_x5587_ -1
     x263 c_e_x4705_ -1
     x263 c_u_x4908_ -1
     x263 c_u_x5463_ -1
     x263 c_u_x5520_ -1
     x263 c_u_x5585_ -1
     x263 c_u_x5688_ -1
     x264 c_e_x4705_ -1
     x264 c_u_x4928_ -1
     x264 c_u_x5591_ -1
     x264 c_u_x5764_ -1
     x265 c_e_x4705_ -1
     x265 c_u_x4930_ -1
     x265 c_u_x5591_ -1
     x265 c_u_x5662_ -1
     x265 c_u_x5665_ -1
     x266 c_e_x4705_ -1
     x266 c_u_x4932_ -1
     x266 c_u_x5662_ -1
     x267 c_e_x4705_ -1
     x267 c_u_x4934_ -1
     x267 c_u_x5583_ -1
     x267 c_u_x5597_ -1
     x267 c_u_x5643_ -1
     x268 c_e_x4705_ -1
     x268 c_u_x4936_ -1
     x268 c_u_x5456_ -1
     x268 c_u_x5585_ -1
     x268 c_u_x5643_ -1
     x268 c_u_x5684_ -1
     x269 c_e_x4705_ -1
     x269 c_u_x4958_ -1
     x269 c_u_x5745_ -1
     x270 c_e_x4705_ -1
     x270 c_u_x4960_ -1
     x270 c_u_x5475_ -1
     x270 c_u_x5665_ -1
     x270 c_u_x5767_ -1
     x271 c_e_x4705_ -1
     x271 c_u_x4962_ -1
     x271 c_u_x5475_ -1
     x271 c_u_x5767_ -1
     x271 c_u_x5806_ -1
     x272 c_e_x4705_ -1
     x272 c_u_x4964_ -1
     x272 c_u_x5597_ -1
     x272 c_u_x5682_ -1
     x272 c_u_x5801_ -1
     x273 c_e_x4705_ -1
     x273 c_u_x4966_ -1
     x273 c_u_x5534_ -1
     x273 c_u_x5656_ -1
     x273 c_u_x5684_ -1
     x273 c_u_x5785_ -1
     x273 c_u_x5801_ -1
     x274 c_e_x4705_ -1
     x274 c_u_x4990_ -1
     x274 c_u_x5729_ -1
     x275 c_e_x4705_ -1
     x275 c_u_x4992_ -1
     x275 c_u_x5542_ -1
     x275 c_u_x5564_ -1
     x275 c_u_x5787_ -1
     x275 c_u_x5806_ -1
     x276 c_e_x4705_ -1
     x276 c_u_x4994_ -1
     x276 c_u_x5492_ -1
     x276 c_u_x5512_ -1
     x276 c_u_x5564_ -1
     x276 c_u_x5682_ -1
     x276 c_u_x5736_ -1
     x276 c_u_x5787_ -1
     x277 c_e_x4707_ -1
     x277 c_u_x4842_ -1
     x277 c_u_x5628_ -1
     x277 c_u_x5700_ -1
     x277 c_u_x5811_ -1
     x278 c_e_x4707_ -1
     x278 c_u_x4844_ -1
     x278 c_u_x5466_ -1
     x278 c_u_x5811_ -1
     x279 c_e_x4707_ -1
     x279 c_u_x4846_ -1
     x279 c_u_x5448_ -1
     x279 c_u_x5725_ -1
     x279 c_u_x5818_ -1
     x280 c_e_x4707_ -1
     x280 c_u_x4854_ -1
     x280 c_u_x5488_ -1
     x281 c_e_x4707_ -1
     x281 c_u_x4856_ -1
     x281 c_u_x5628_ -1
     x281 c_u_x5705_ -1
     x282 c_e_x4707_ -1
     x282 c_u_x4858_ -1
     x282 c_u_x5466_ -1
     x282 c_u_x5703_ -1
     x282 c_u_x5723_ -1
     x283 c_e_x4707_ -1
     x283 c_u_x4860_ -1
     x283 c_u_x5448_ -1
     x283 c_u_x5680_ -1
     x283 c_u_x5703_ -1
     x283 c_u_x5725_ -1
     x284 c_e_x4707_ -1
     x284 c_u_x4862_ -1
     x284 c_u_x5602_ -1
     x284 c_u_x5613_ -1
     x284 c_u_x5680_ -1
     x284 c_u_x5814_ -1
     x285 c_e_x4707_ -1
     x285 c_u_x4872_ -1
     x285 c_u_x5483_ -1
     x285 c_u_x5488_ -1
     x285 c_u_x5639_ -1
     x285 c_u_x5824_ -1
     x286 c_e_x4707_ -1
     x286 c_u_x4874_ -1
     x286 c_u_x5639_ -1
     x286 c_u_x5647_ -1
     x286 c_u_x5705_ -1
     x286 c_u_x5775_ -1
     x287 c_e_x4707_ -1
     x287 c_u_x4876_ -1
     x287 c_u_x5442_ -1
     x287 c_u_x5693_ -1
     x287 c_u_x5723_ -1
     x288 c_e_x4707_ -1
     x288 c_u_x4878_ -1
     x288 c_u_x5442_ -1
     x288 c_u_x5497_ -1
     x288 c_u_x5573_ -1
     x288 c_u_x5610_ -1
     x289 c_e_x4707_ -1
     x289 c_u_x4880_ -1
     x289 c_u_x5464_ -1
     x289 c_u_x5602_ -1
     x289 c_u_x5610_ -1
     x289 c_u_x5688_ -1
     x290 c_e_x4707_ -1
     x290 c_u_x4900_ -1
     x290 c_u_x5764_ -1
     x290 c_u_x5824_ -1
     x291 c_e_x4707_ -1
     x291 c_u_x4902_ -1
     x291 c_u_x5509_ -1
     x291 c_u_x5647_ -1
     x291 c_u_x5775_ -1
     x292 c_e_x4707_ -1
     x292 c_u_x4904_ -1
     x292 c_u_x5509_ -1
     x292 c_u_x5587_ -1
     x292 c_u_x5693_ -1
     x293 c_e_x4707_ -1
     x293 c_u_x4906_ -1
     x293 c_u_x5463_ -1
     x293 c_u_x5497_ -1
     x293 c_u_x5583_ -1
     x293 c_u_x5587_ -1
     x294 c_e_x4707_ -1
     x294 c_u_x4908_ -1
     x294 c_u_x5463_ -1
     x294 c_u_x5520_ -1
     x294 c_u_x5585_ -1
     x294 c_u_x5688_ -1
     x295 c_e_x4707_ -1
     x295 c_u_x4928_ -1
     x295 c_u_x5591_ -1
     x295 c_u_x5764_ -1
     x296 c_e_x4707_ -1
     x296 c_u_x4930_ -1
     x296 c_u_x5591_ -1
     x296 c_u_x5662_ -1
     x296 c_u_x5665_ -1
     x297 c_e_x4707_ -1
     x297 c_u_x4932_ -1
     x297 c_u_x5662_ -1
     x298 c_e_x4707_ -1
     x298 c_u_x4934_ -1
     x298 c_u_x5583_ -1
     x298 c_u_x5597_ -1
     x298 c_u_x5643_ -1
     x299 c_e_x4707_ -1
     x299 c_u_x4936_ -1
     x299 c_u_x5456_ -1
     x299 c_u_x5585_ -1
     x299 c_u_x5643_ -1
     x299 c_u_x5684_ -1
     x300 c_e_x4707_ -1
     x300 c_u_x4960_ -1
     x300 c_u_x5475_ -1
     x300 c_u_x5665_ -1
     x300 c_u_x5767_ -1
     x301 c_e_x4707_ -1
     x301 c_u_x4962_ -1
     x301 c_u_x5475_ -1
     x301 c_u_x5767_ -1
     x301 c_u_x5806_ -1
     x302 c_e_x4709_ -1
     x302 c_u_x4830_ -1
     x303 c_e_x4709_ -1
     x303 c_u_x4832_ -1
     x304 c_e_x4709_ -1
     x304 c_u_x4834_ -1
     x304 c_u_x5615_ -1
     x304 c_u_x5833_ -1
     x305 c_e_x4709_ -1
     x305 c_u_x4840_ -1
     x305 c_u_x5700_ -1
     x306 c_e_x4709_ -1
     x306 c_u_x4842_ -1
     x306 c_u_x5628_ -1
     x306 c_u_x5700_ -1
     x306 c_u_x5811_ -1
     x307 c_e_x4709_ -1
     x307 c_u_x4844_ -1
     x307 c_u_x5466_ -1
     x307 c_u_x5811_ -1
     x308 c_e_x4709_ -1
     x308 c_u_x4846_ -1
     x308 c_u_x5448_ -1
     x308 c_u_x5725_ -1
     x308 c_u_x5818_ -1
     x309 c_e_x4709_ -1
     x309 c_u_x4847_ -1
     x309 c_u_x5613_ -1
     x309 c_u_x5663_ -1
     x309 c_u_x5818_ -1
     x310 c_e_x4709_ -1
     x310 c_u_x4854_ -1
     x310 c_u_x5488_ -1
     x311 c_e_x4709_ -1
     x311 c_u_x4856_ -1
     x311 c_u_x5628_ -1
     x311 c_u_x5705_ -1
     x312 c_e_x4709_ -1
     x312 c_u_x4858_ -1
     x312 c_u_x5466_ -1
     x312 c_u_x5723_ -1
     x313 c_e_x4709_ -1
     x313 c_u_x4860_ -1
     x313 c_u_x5448_ -1
     x313 c_u_x5680_ -1
     x313 c_u_x5703_ -1
     x313 c_u_x5725_ -1
     x314 c_e_x4709_ -1
     x314 c_u_x4862_ -1
     x314 c_u_x5602_ -1
     x314 c_u_x5613_ -1
     x314 c_u_x5680_ -1
     x314 c_u_x5814_ -1
     x315 c_e_x4709_ -1
     x315 c_u_x4872_ -1
     x315 c_u_x5483_ -1
     x315 c_u_x5488_ -1
     x315 c_u_x5639_ -1
     x315 c_u_x5824_ -1
     x316 c_e_x4709_ -1
     x316 c_u_x4874_ -1
     x316 c_u_x5639_ -1
     x316 c_u_x5647_ -1
     x316 c_u_x5705_ -1
     x316 c_u_x5775_ -1
     x317 c_e_x4709_ -1
     x317 c_u_x4876_ -1
     x317 c_u_x5442_ -1
     x317 c_u_x5693_ -1
     x317 c_u_x5723_ -1
     x318 c_e_x4709_ -1
     x318 c_u_x4878_ -1
     x318 c_u_x5442_ -1
     x318 c_u_x5497_ -1
     x318 c_u_x5573_ -1
     x318 c_u_x5610_ -1
     x319 c_e_x4709_ -1
     x319 c_u_x4880_ -1
     x319 c_u_x5464_ -1
     x319 c_u_x5602_ -1
     x319 c_u_x5610_ -1
     x319 c_u_x5688_ -1
     x320 c_e_x4709_ -1
     x320 c_u_x4900_ -1
     x320 c_u_x5824_ -1
     x321 c_e_x4709_ -1
     x321 c_u_x4902_ -1
     x321 c_u_x5509_ -1
     x321 c_u_x5647_ -1
     x321 c_u_x5775_ -1
     x322 c_e_x4709_ -1
     x322 c_u_x4904_ -1
     x322 c_u_x5509_ -1
     x322 c_u_x5587_ -1
     x322 c_u_x5693_ -1
     x323 c_e_x4709_ -1
     x323 c_u_x4906_ -1
     x323 c_u_x5463_ -1
     x323 c_u_x5497_ -1
     x323 c_u_x5583_ -1
     x323 c_u_x5587_ -1
     x324 c_e_x4709_ -1
     x324 c_u_x4908_ -1
     x324 c_u_x5463_ -1
     x324 c_u_x5520_ -1
     x324 c_u_x5585_ -1
     x324 c_u_x5688_ -1
     x325 c_e_x4709_ -1
     x325 c_u_x4932_ -1
     x325 c_u_x5662_ -1
     x326 x4687 1.8423847238302142e-05
     x326 c_e_x4711_ -1
     x327 x4687 0.00056008495604438534
     x327 c_e_x4711_ -1
     x328 x4687 0.00056008495604438534
     x328 c_e_x4711_ -1
     x328 c_u_x5833_ -1
     x329 x4687 1.8423847238302142e-05
     x329 c_e_x4711_ -1
     x330 c_e_x4711_ -1
     x330 c_u_x4830_ -1
     x331 c_e_x4711_ -1
     x331 c_u_x4832_ -1
     x332 c_e_x4711_ -1
     x332 c_u_x4834_ -1
     x332 c_u_x5615_ -1
     x332 c_u_x5833_ -1
     x333 x4687 0.00054534587825374352
     x333 c_e_x4711_ -1
     x333 c_u_x5473_ -1
     x333 c_u_x5615_ -1
     x334 c_e_x4711_ -1
     x334 c_u_x4840_ -1
     x334 c_u_x5700_ -1
     x335 c_e_x4711_ -1
     x335 c_u_x4842_ -1
     x335 c_u_x5628_ -1
     x335 c_u_x5700_ -1
     x335 c_u_x5811_ -1
     x336 c_e_x4711_ -1
     x336 c_u_x4844_ -1
     x336 c_u_x5466_ -1
     x336 c_u_x5811_ -1
     x337 c_e_x4711_ -1
     x337 c_u_x4846_ -1
     x337 c_u_x5448_ -1
     x338 c_e_x4711_ -1
     x338 c_u_x4847_ -1
     x338 c_u_x5613_ -1
     x338 c_u_x5663_ -1
     x338 c_u_x5818_ -1
     x339 c_e_x4711_ -1
     x339 c_u_x4854_ -1
     x339 c_u_x5488_ -1
     x340 c_e_x4711_ -1
     x340 c_u_x4856_ -1
     x340 c_u_x5628_ -1
     x340 c_u_x5705_ -1
     x341 c_e_x4711_ -1
     x341 c_u_x4858_ -1
     x341 c_u_x5466_ -1
     x341 c_u_x5703_ -1
     x341 c_u_x5723_ -1
     x342 c_e_x4711_ -1
     x342 c_u_x4860_ -1
     x342 c_u_x5448_ -1
     x342 c_u_x5680_ -1
     x342 c_u_x5703_ -1
     x342 c_u_x5725_ -1
     x343 c_e_x4711_ -1
     x343 c_u_x4862_ -1
     x343 c_u_x5602_ -1
     x343 c_u_x5613_ -1
     x343 c_u_x5680_ -1
     x343 c_u_x5814_ -1
     x344 c_e_x4711_ -1
     x344 c_u_x4872_ -1
     x344 c_u_x5483_ -1
     x344 c_u_x5488_ -1
     x344 c_u_x5639_ -1
     x344 c_u_x5824_ -1
     x345 c_e_x4711_ -1
     x345 c_u_x4874_ -1
     x345 c_u_x5639_ -1
     x345 c_u_x5647_ -1
     x345 c_u_x5705_ -1
     x345 c_u_x5775_ -1
     x346 c_e_x4711_ -1
     x346 c_u_x4876_ -1
     x346 c_u_x5442_ -1
     x346 c_u_x5693_ -1
     x346 c_u_x5723_ -1
     x347 c_e_x4711_ -1
     x347 c_u_x4878_ -1
     x347 c_u_x5442_ -1
     x347 c_u_x5497_ -1
     x347 c_u_x5573_ -1
     x347 c_u_x5610_ -1
     x348 c_e_x4711_ -1
     x348 c_u_x4880_ -1
     x348 c_u_x5464_ -1
     x348 c_u_x5602_ -1
     x348 c_u_x5610_ -1
     x348 c_u_x5688_ -1
     x349 c_e_x4711_ -1
     x349 c_u_x4904_ -1
     x349 c_u_x5509_ -1
     x349 c_u_x5587_ -1
     x349 c_u_x5693_ -1
     x350 c_e_x4713_ -1
     x350 c_u_x4870_ -1
     x350 c_u_x5483_ -1
     x351 c_e_x4713_ -1
     x351 c_u_x4872_ -1
     x351 c_u_x5483_ -1
     x351 c_u_x5488_ -1
     x351 c_u_x5639_ -1
     x351 c_u_x5824_ -1
     x352 c_e_x4713_ -1
     x352 c_u_x4874_ -1
     x352 c_u_x5639_ -1
     x352 c_u_x5647_ -1
     x352 c_u_x5705_ -1
     x352 c_u_x5775_ -1
     x353 c_e_x4713_ -1
     x353 c_u_x4876_ -1
     x353 c_u_x5442_ -1
     x353 c_u_x5693_ -1
     x353 c_u_x5723_ -1
     x354 c_e_x4713_ -1
     x354 c_u_x4878_ -1
     x354 c_u_x5442_ -1
     x354 c_u_x5497_ -1
     x354 c_u_x5573_ -1
     x354 c_u_x5610_ -1
     x355 c_e_x4713_ -1
     x355 c_u_x4898_ -1
     x355 c_u_x5741_ -1
     x356 c_e_x4713_ -1
     x356 c_u_x4900_ -1
     x356 c_u_x5764_ -1
     x356 c_u_x5824_ -1
     x357 c_e_x4713_ -1
     x357 c_u_x4902_ -1
     x357 c_u_x5509_ -1
     x357 c_u_x5647_ -1
     x357 c_u_x5775_ -1
     x358 c_e_x4713_ -1
     x358 c_u_x4904_ -1
     x358 c_u_x5509_ -1
     x358 c_u_x5587_ -1
     x358 c_u_x5693_ -1
     x359 c_e_x4713_ -1
     x359 c_u_x4906_ -1
     x359 c_u_x5463_ -1
     x359 c_u_x5497_ -1
     x359 c_u_x5583_ -1
     x359 c_u_x5587_ -1
     x360 c_e_x4713_ -1
     x360 c_u_x4926_ -1
     x360 c_u_x5741_ -1
     x361 c_e_x4713_ -1
     x361 c_u_x4928_ -1
     x361 c_u_x5591_ -1
     x361 c_u_x5764_ -1
     x362 c_e_x4713_ -1
     x362 c_u_x4930_ -1
     x362 c_u_x5591_ -1
     x362 c_u_x5662_ -1
     x362 c_u_x5665_ -1
     x363 c_e_x4713_ -1
     x363 c_u_x4932_ -1
     x363 c_u_x5662_ -1
     x364 c_e_x4713_ -1
     x364 c_u_x4934_ -1
     x364 c_u_x5583_ -1
     x364 c_u_x5597_ -1
     x364 c_u_x5643_ -1
     x365 c_e_x4713_ -1
     x365 c_u_x4956_ -1
     x365 c_u_x5745_ -1
     x366 c_e_x4713_ -1
     x366 c_u_x4958_ -1
     x366 c_u_x5745_ -1
     x367 c_e_x4713_ -1
     x367 c_u_x4960_ -1
     x367 c_u_x5475_ -1
     x367 c_u_x5665_ -1
     x367 c_u_x5767_ -1
     x368 c_e_x4713_ -1
     x368 c_u_x4962_ -1
     x368 c_u_x5475_ -1
     x368 c_u_x5767_ -1
     x368 c_u_x5806_ -1
     x369 c_e_x4713_ -1
     x369 c_u_x4964_ -1
     x369 c_u_x5597_ -1
     x369 c_u_x5682_ -1
     x369 c_u_x5801_ -1
     x370 c_e_x4713_ -1
     x370 c_u_x4988_ -1
     x370 c_u_x5561_ -1
     x371 c_e_x4713_ -1
     x371 c_u_x4990_ -1
     x371 c_u_x5729_ -1
     x372 c_e_x4713_ -1
     x372 c_u_x4992_ -1
     x372 c_u_x5542_ -1
     x372 c_u_x5564_ -1
     x372 c_u_x5787_ -1
     x372 c_u_x5806_ -1
     x373 c_e_x4715_ -1
     x373 c_u_x4870_ -1
     x373 c_u_x5483_ -1
     x374 c_e_x4715_ -1
     x374 c_u_x4872_ -1
     x374 c_u_x5483_ -1
     x374 c_u_x5488_ -1
     x374 c_u_x5639_ -1
     x374 c_u_x5824_ -1
     x375 c_e_x4715_ -1
     x375 c_u_x4874_ -1
     x375 c_u_x5639_ -1
     x375 c_u_x5647_ -1
     x375 c_u_x5705_ -1
     x375 c_u_x5775_ -1
     x376 c_e_x4715_ -1
     x376 c_u_x4896_ -1
     x377 c_e_x4715_ -1
     x377 c_u_x4898_ -1
     x377 c_u_x5741_ -1
     x378 c_e_x4715_ -1
     x378 c_u_x4900_ -1
     x378 c_u_x5824_ -1
     x379 c_e_x4715_ -1
     x379 c_u_x4902_ -1
     x379 c_u_x5509_ -1
     x379 c_u_x5647_ -1
     x379 c_u_x5775_ -1
     x380 c_e_x4715_ -1
     x380 c_u_x4904_ -1
     x380 c_u_x5509_ -1
     x380 c_u_x5587_ -1
     x380 c_u_x5693_ -1
     x381 c_e_x4715_ -1
     x381 c_u_x4924_ -1
     x382 c_e_x4715_ -1
     x382 c_u_x4926_ -1
     x382 c_u_x5741_ -1
     x383 c_e_x4715_ -1
     x383 c_u_x4928_ -1
     x383 c_u_x5591_ -1
     x383 c_u_x5764_ -1
     x384 c_e_x4715_ -1
     x384 c_u_x4930_ -1
     x384 c_u_x5591_ -1
     x384 c_u_x5662_ -1
     x384 c_u_x5665_ -1
     x385 c_e_x4715_ -1
     x385 c_u_x4932_ -1
     x385 c_u_x5662_ -1
     x386 c_e_x4715_ -1
     x386 c_u_x4954_ -1
     x387 c_e_x4715_ -1
     x387 c_u_x4956_ -1
     x387 c_u_x5745_ -1
     x388 c_e_x4715_ -1
     x388 c_u_x4958_ -1
     x388 c_u_x5745_ -1
     x389 c_e_x4715_ -1
     x389 c_u_x4960_ -1
     x389 c_u_x5475_ -1
     x389 c_u_x5665_ -1
     x390 c_e_x4715_ -1
     x390 c_u_x4962_ -1
     x390 c_u_x5475_ -1
     x390 c_u_x5767_ -1
     x390 c_u_x5806_ -1
     x391 c_e_x4715_ -1
     x391 c_u_x4984_ -1
     x391 c_u_x5773_ -1
     x392 c_e_x4715_ -1
     x392 c_u_x4986_ -1
     x392 c_u_x5559_ -1
     x393 c_e_x4715_ -1
     x393 c_u_x4988_ -1
     x393 c_u_x5561_ -1
     x394 c_e_x4715_ -1
     x394 c_u_x4990_ -1
     x394 c_u_x5729_ -1
     x395 c_e_x4715_ -1
     x395 c_u_x4992_ -1
     x395 c_u_x5542_ -1
     x395 c_u_x5564_ -1
     x395 c_u_x5787_ -1
     x395 c_u_x5806_ -1
     x396 c_e_x4715_ -1
     x396 c_u_x5016_ -1
     x396 c_u_x5559_ -1
     x396 c_u_x5619_ -1
     x397 c_e_x4715_ -1
     x397 c_u_x5018_ -1
     x397 c_u_x5561_ -1
     x397 c_u_x5589_ -1
     x397 c_u_x5619_ -1
     x398 c_e_x4715_ -1
     x398 c_u_x5020_ -1
     x398 c_u_x5501_ -1
     x398 c_u_x5589_ -1
     x398 c_u_x5695_ -1
     x398 c_u_x5729_ -1
     x399 c_e_x4717_ -1
     x399 c_u_x4896_ -1
     x400 c_e_x4717_ -1
     x400 c_u_x4898_ -1
     x401 c_e_x4717_ -1
     x401 c_u_x4900_ -1
     x401 c_u_x5824_ -1
     x402 c_e_x4717_ -1
     x402 c_u_x4902_ -1
     x402 c_u_x5509_ -1
     x402 c_u_x5647_ -1
     x402 c_u_x5775_ -1
     x403 x4687 1.8423847238302142e-05
     x403 c_e_x4717_ -1
     x404 c_e_x4717_ -1
     x404 c_u_x4924_ -1
     x405 c_e_x4717_ -1
     x405 c_u_x4926_ -1
     x405 c_u_x5741_ -1
     x406 c_e_x4717_ -1
     x406 c_u_x4928_ -1
     x406 c_u_x5591_ -1
     x406 c_u_x5764_ -1
     x407 c_e_x4717_ -1
     x407 c_u_x4930_ -1
     x407 c_u_x5591_ -1
     x407 c_u_x5662_ -1
     x407 c_u_x5665_ -1
     x408 x4687 0.001643407173656552
     x408 c_e_x4717_ -1
     x409 c_e_x4717_ -1
     x409 c_u_x4954_ -1
     x410 c_e_x4717_ -1
     x410 c_u_x4956_ -1
     x410 c_u_x5745_ -1
     x411 c_e_x4717_ -1
     x411 c_u_x4958_ -1
     x411 c_u_x5745_ -1
     x412 c_e_x4717_ -1
     x412 c_u_x4960_ -1
     x412 c_u_x5475_ -1
     x412 c_u_x5665_ -1
     x413 x4687 0.001643407173656552
     x413 c_e_x4717_ -1
     x414 c_e_x4717_ -1
     x414 c_u_x4984_ -1
     x414 c_u_x5773_ -1
     x415 c_e_x4717_ -1
     x415 c_u_x4986_ -1
     x415 c_u_x5559_ -1
     x416 c_e_x4717_ -1
     x416 c_u_x4988_ -1
     x416 c_u_x5561_ -1
     x417 c_e_x4717_ -1
     x417 c_u_x4990_ -1
     x417 c_u_x5729_ -1
     x418 x4687 1.8423847238302142e-05
     x418 c_e_x4717_ -1
     x418 c_u_x5773_ -1
     x419 c_e_x4717_ -1
     x419 c_u_x5016_ -1
     x419 c_u_x5559_ -1
     x419 c_u_x5619_ -1
     x420 c_e_x4717_ -1
     x420 c_u_x5018_ -1
     x420 c_u_x5561_ -1
     x420 c_u_x5589_ -1
     x420 c_u_x5619_ -1
     x421 c_e_x4717_ -1
     x421 c_u_x5020_ -1
     x421 c_u_x5501_ -1
     x421 c_u_x5589_ -1
     x421 c_u_x5695_ -1
     x421 c_u_x5729_ -1
     x422 c_e_x4719_ -1
     x422 c_u_x4906_ -1
     x422 c_u_x5463_ -1
     x422 c_u_x5497_ -1
     x422 c_u_x5573_ -1
     x422 c_u_x5583_ -1
     x422 c_u_x5587_ -1
     x423 c_e_x4719_ -1
     x423 c_u_x4908_ -1
     x423 c_u_x5463_ -1
     x423 c_u_x5520_ -1
     x423 c_u_x5585_ -1
     x423 c_u_x5688_ -1
     x424 c_e_x4719_ -1
     x424 c_u_x4909_ -1
     x424 c_u_x5451_ -1
     x424 c_u_x5520_ -1
     x424 c_u_x5578_ -1
     x424 c_u_x5649_ -1
     x424 c_u_x5802_ -1
     x425 c_e_x4719_ -1
     x425 c_u_x4910_ -1
     x425 c_u_x5578_ -1
     x425 c_u_x5701_ -1
     x425 c_u_x5730_ -1
     x425 c_u_x5815_ -1
     x426 c_e_x4719_ -1
     x426 c_u_x4934_ -1
     x426 c_u_x5583_ -1
     x426 c_u_x5597_ -1
     x426 c_u_x5643_ -1
     x427 c_e_x4719_ -1
     x427 c_u_x4936_ -1
     x427 c_u_x5585_ -1
     x427 c_u_x5643_ -1
     x427 c_u_x5684_ -1
     x428 c_e_x4719_ -1
     x428 c_u_x4937_ -1
     x428 c_u_x5451_ -1
     x428 c_u_x5456_ -1
     x428 c_u_x5652_ -1
     x429 c_e_x4719_ -1
     x429 c_u_x4938_ -1
     x429 c_u_x5620_ -1
     x429 c_u_x5815_ -1
     x429 c_u_x5819_ -1
     x429 c_u_x5820_ -1
     x430 c_e_x4719_ -1
     x430 c_u_x4939_ -1
     x430 c_u_x5495_ -1
     x430 c_u_x5594_ -1
     x430 c_u_x5620_ -1
     x430 c_u_x5828_ -1
     x431 c_e_x4719_ -1
     x431 c_u_x4962_ -1
     x431 c_u_x5475_ -1
     x431 c_u_x5767_ -1
     x431 c_u_x5806_ -1
     x432 c_e_x4719_ -1
     x432 c_u_x4964_ -1
     x432 c_u_x5597_ -1
     x432 c_u_x5682_ -1
     x432 c_u_x5801_ -1
     x433 c_e_x4719_ -1
     x433 c_u_x4966_ -1
     x433 c_u_x5534_ -1
     x433 c_u_x5656_ -1
     x433 c_u_x5684_ -1
     x433 c_u_x5785_ -1
     x433 c_u_x5801_ -1
     x434 c_e_x4719_ -1
     x434 c_u_x4968_ -1
     x434 c_u_x5534_ -1
     x434 c_u_x5652_ -1
     x434 c_u_x5761_ -1
     x434 c_u_x5785_ -1
     x435 c_e_x4719_ -1
     x435 c_u_x4969_ -1
     x435 c_u_x5446_ -1
     x435 c_u_x5718_ -1
     x435 c_u_x5761_ -1
     x435 c_u_x5819_ -1
     x435 c_u_x5820_ -1
     x436 c_e_x4719_ -1
     x436 c_u_x4970_ -1
     x436 c_u_x5495_ -1
     x436 c_u_x5668_ -1
     x436 c_u_x5718_ -1
     x436 c_u_x5752_ -1
     x437 c_e_x4719_ -1
     x437 c_u_x4994_ -1
     x437 c_u_x5492_ -1
     x437 c_u_x5512_ -1
     x437 c_u_x5564_ -1
     x437 c_u_x5651_ -1
     x437 c_u_x5682_ -1
     x437 c_u_x5736_ -1
     x438 c_e_x4719_ -1
     x438 c_u_x4996_ -1
     x438 c_u_x5550_ -1
     x438 c_u_x5656_ -1
     x438 c_u_x5736_ -1
     x438 c_u_x5782_ -1
     x439 c_e_x4719_ -1
     x439 c_u_x4998_ -1
     x439 c_u_x5468_ -1
     x439 c_u_x5782_ -1
     x439 c_u_x5831_ -1
     x440 c_e_x4719_ -1
     x440 c_u_x5000_ -1
     x440 c_u_x5446_ -1
     x440 c_u_x5461_ -1
     x440 c_u_x5571_ -1
     x440 c_u_x5577_ -1
     x441 c_e_x4719_ -1
     x441 c_u_x5001_ -1
     x441 c_u_x5461_ -1
     x441 c_u_x5522_ -1
     x441 c_u_x5668_ -1
     x441 c_u_x5795_ -1
     x442 c_e_x4719_ -1
     x442 c_u_x5024_ -1
     x442 c_u_x5453_ -1
     x442 c_u_x5492_ -1
     x442 c_u_x5512_ -1
     x442 c_u_x5593_ -1
     x442 c_u_x5605_ -1
     x442 c_u_x5651_ -1
     x443 c_e_x4719_ -1
     x443 c_u_x5026_ -1
     x443 c_u_x5453_ -1
     x443 c_u_x5550_ -1
     x443 c_u_x5686_ -1
     x443 c_u_x5790_ -1
     x444 c_e_x4719_ -1
     x444 c_u_x5028_ -1
     x444 c_u_x5468_ -1
     x444 c_u_x5503_ -1
     x444 c_u_x5568_ -1
     x444 c_u_x5727_ -1
     x444 c_u_x5790_ -1
     x445 c_e_x4719_ -1
     x445 c_u_x5030_ -1
     x445 c_u_x5503_ -1
     x445 c_u_x5552_ -1
     x445 c_u_x5571_ -1
     x445 c_u_x5727_ -1
     x445 c_u_x5754_ -1
     x445 c_u_x5792_ -1
     x446 c_e_x4719_ -1
     x446 c_u_x4968_ -1
     x446 c_u_x5534_ -1
     x446 c_u_x5577_ -1
     x446 c_u_x5761_ -1
     x446 c_u_x5785_ -1
     x446 c_u_x5831_ -1
     x447 c_e_x4721_ -1
     x447 c_u_x4934_ -1
     x447 c_u_x5583_ -1
     x447 c_u_x5597_ -1
     x447 c_u_x5643_ -1
     x448 c_e_x4721_ -1
     x448 c_u_x4936_ -1
     x448 c_u_x5456_ -1
     x448 c_u_x5585_ -1
     x448 c_u_x5643_ -1
     x448 c_u_x5684_ -1
     x449 c_e_x4721_ -1
     x449 c_u_x4937_ -1
     x449 c_u_x5451_ -1
     x449 c_u_x5456_ -1
     x449 c_u_x5652_ -1
     x450 c_e_x4721_ -1
     x450 c_u_x4938_ -1
     x450 c_u_x5620_ -1
     x450 c_u_x5815_ -1
     x450 c_u_x5819_ -1
     x450 c_u_x5820_ -1
     x451 c_e_x4721_ -1
     x451 c_u_x4964_ -1
     x451 c_u_x5597_ -1
     x451 c_u_x5682_ -1
     x451 c_u_x5801_ -1
     x452 c_e_x4721_ -1
     x452 c_u_x4966_ -1
     x452 c_u_x5534_ -1
     x452 c_u_x5656_ -1
     x452 c_u_x5684_ -1
     x452 c_u_x5785_ -1
     x452 c_u_x5801_ -1
     x453 c_e_x4721_ -1
     x453 c_u_x4968_ -1
     x453 c_u_x5534_ -1
     x453 c_u_x5652_ -1
     x453 c_u_x5761_ -1
     x453 c_u_x5785_ -1
     x454 c_e_x4721_ -1
     x454 c_u_x4969_ -1
     x454 c_u_x5446_ -1
     x454 c_u_x5718_ -1
     x454 c_u_x5761_ -1
     x454 c_u_x5819_ -1
     x454 c_u_x5820_ -1
     x455 c_e_x4721_ -1
     x455 c_u_x4970_ -1
     x455 c_u_x5495_ -1
     x455 c_u_x5668_ -1
     x455 c_u_x5718_ -1
     x455 c_u_x5752_ -1
     x456 c_e_x4721_ -1
     x456 c_u_x4992_ -1
     x456 c_u_x5542_ -1
     x456 c_u_x5564_ -1
     x456 c_u_x5787_ -1
     x456 c_u_x5806_ -1
     x457 c_e_x4721_ -1
     x457 c_u_x4994_ -1
     x457 c_u_x5492_ -1
     x457 c_u_x5512_ -1
     x457 c_u_x5564_ -1
     x457 c_u_x5682_ -1
     x457 c_u_x5736_ -1
     x458 c_e_x4721_ -1
     x458 c_u_x4996_ -1
     x458 c_u_x5550_ -1
     x458 c_u_x5656_ -1
     x458 c_u_x5736_ -1
     x458 c_u_x5782_ -1
     x459 c_e_x4721_ -1
     x459 c_u_x4998_ -1
     x459 c_u_x5468_ -1
     x459 c_u_x5782_ -1
     x459 c_u_x5831_ -1
     x460 c_e_x4721_ -1
     x460 c_u_x5000_ -1
     x460 c_u_x5446_ -1
     x460 c_u_x5461_ -1
     x460 c_u_x5571_ -1
     x460 c_u_x5577_ -1
     x461 c_e_x4721_ -1
     x461 c_u_x5001_ -1
     x461 c_u_x5461_ -1
     x461 c_u_x5522_ -1
     x461 c_u_x5668_ -1
     x461 c_u_x5795_ -1
     x462 c_e_x4721_ -1
     x462 c_u_x5024_ -1
     x462 c_u_x5453_ -1
     x462 c_u_x5492_ -1
     x462 c_u_x5593_ -1
     x462 c_u_x5605_ -1
     x462 c_u_x5651_ -1
     x463 c_e_x4721_ -1
     x463 c_u_x5026_ -1
     x463 c_u_x5453_ -1
     x463 c_u_x5550_ -1
     x463 c_u_x5686_ -1
     x463 c_u_x5790_ -1
     x464 c_e_x4721_ -1
     x464 c_u_x5028_ -1
     x464 c_u_x5468_ -1
     x464 c_u_x5503_ -1
     x464 c_u_x5568_ -1
     x464 c_u_x5727_ -1
     x464 c_u_x5790_ -1
     x465 c_e_x4721_ -1
     x465 c_u_x5030_ -1
     x465 c_u_x5503_ -1
     x465 c_u_x5552_ -1
     x465 c_u_x5571_ -1
     x465 c_u_x5727_ -1
     x465 c_u_x5754_ -1
     x465 c_u_x5792_ -1
     x466 c_e_x4721_ -1
     x466 c_u_x5032_ -1
     x466 c_u_x5517_ -1
     x466 c_u_x5522_ -1
     x466 c_u_x5552_ -1
     x466 c_u_x5676_ -1
     x466 c_u_x5754_ -1
     x467 c_e_x4721_ -1
     x467 c_u_x5050_ -1
     x467 c_u_x5605_ -1
     x467 c_u_x5635_ -1
     x467 c_u_x5734_ -1
     x468 c_e_x4721_ -1
     x468 c_u_x5052_ -1
     x468 c_u_x5486_ -1
     x468 c_u_x5686_ -1
     x468 c_u_x5734_ -1
     x469 c_e_x4721_ -1
     x469 c_u_x5054_ -1
     x469 c_u_x5486_ -1
     x469 c_u_x5568_ -1
     x469 c_u_x5641_ -1
     x470 c_e_x4721_ -1
     x470 c_u_x5056_ -1
     x470 c_u_x5575_ -1
     x470 c_u_x5641_ -1
     x470 c_u_x5792_ -1
     x471 c_e_x4721_ -1
     x471 c_u_x4968_ -1
     x471 c_u_x5534_ -1
     x471 c_u_x5577_ -1
     x471 c_u_x5761_ -1
     x471 c_u_x5785_ -1
     x472 c_e_x4723_ -1
     x472 c_u_x4964_ -1
     x472 c_u_x5597_ -1
     x472 c_u_x5682_ -1
     x472 c_u_x5801_ -1
     x473 c_e_x4723_ -1
     x473 c_u_x4966_ -1
     x473 c_u_x5534_ -1
     x473 c_u_x5656_ -1
     x473 c_u_x5684_ -1
     x473 c_u_x5785_ -1
     x473 c_u_x5801_ -1
     x474 c_e_x4723_ -1
     x474 c_u_x4968_ -1
     x474 c_u_x5534_ -1
     x474 c_u_x5652_ -1
     x474 c_u_x5761_ -1
     x474 c_u_x5785_ -1
     x475 c_e_x4723_ -1
     x475 c_u_x4969_ -1
     x475 c_u_x5446_ -1
     x475 c_u_x5718_ -1
     x475 c_u_x5761_ -1
     x475 c_u_x5819_ -1
     x475 c_u_x5820_ -1
     x476 c_e_x4723_ -1
     x476 c_u_x4994_ -1
     x476 c_u_x5492_ -1
     x476 c_u_x5512_ -1
     x476 c_u_x5564_ -1
     x476 c_u_x5651_ -1
     x476 c_u_x5682_ -1
     x476 c_u_x5736_ -1
     x477 c_e_x4723_ -1
     x477 c_u_x4996_ -1
     x477 c_u_x5550_ -1
     x477 c_u_x5656_ -1
     x477 c_u_x5736_ -1
     x477 c_u_x5782_ -1
     x478 c_e_x4723_ -1
     x478 c_u_x4998_ -1
     x478 c_u_x5468_ -1
     x478 c_u_x5782_ -1
     x478 c_u_x5831_ -1
     x479 c_e_x4723_ -1
     x479 c_u_x5000_ -1
     x479 c_u_x5446_ -1
     x479 c_u_x5461_ -1
     x479 c_u_x5571_ -1
     x479 c_u_x5577_ -1
     x480 c_e_x4723_ -1
     x480 c_u_x5001_ -1
     x480 c_u_x5461_ -1
     x480 c_u_x5522_ -1
     x480 c_u_x5668_ -1
     x481 c_e_x4723_ -1
     x481 c_u_x5022_ -1
     x481 c_u_x5501_ -1
     x481 c_u_x5542_ -1
     x481 c_u_x5593_ -1
     x482 c_e_x4723_ -1
     x482 c_u_x5024_ -1
     x482 c_u_x5453_ -1
     x482 c_u_x5492_ -1
     x482 c_u_x5593_ -1
     x482 c_u_x5605_ -1
     x482 c_u_x5651_ -1
     x483 c_e_x4723_ -1
     x483 c_u_x5026_ -1
     x483 c_u_x5453_ -1
     x483 c_u_x5550_ -1
     x483 c_u_x5686_ -1
     x483 c_u_x5790_ -1
     x484 c_e_x4723_ -1
     x484 c_u_x5028_ -1
     x484 c_u_x5468_ -1
     x484 c_u_x5503_ -1
     x484 c_u_x5568_ -1
     x484 c_u_x5727_ -1
     x484 c_u_x5790_ -1
     x485 c_e_x4723_ -1
     x485 c_u_x5030_ -1
     x485 c_u_x5503_ -1
     x485 c_u_x5552_ -1
     x485 c_u_x5571_ -1
     x485 c_u_x5727_ -1
     x485 c_u_x5754_ -1
     x485 c_u_x5792_ -1
     x486 c_e_x4723_ -1
     x486 c_u_x5032_ -1
     x486 c_u_x5517_ -1
     x486 c_u_x5522_ -1
     x486 c_u_x5552_ -1
     x486 c_u_x5676_ -1
     x486 c_u_x5754_ -1
     x487 c_e_x4723_ -1
     x487 c_u_x5050_ -1
     x487 c_u_x5605_ -1
     x487 c_u_x5635_ -1
     x487 c_u_x5734_ -1
     x488 c_e_x4723_ -1
     x488 c_u_x5052_ -1
     x488 c_u_x5486_ -1
     x488 c_u_x5686_ -1
     x488 c_u_x5734_ -1
     x489 c_e_x4723_ -1
     x489 c_u_x5054_ -1
     x489 c_u_x5486_ -1
     x489 c_u_x5568_ -1
     x489 c_u_x5641_ -1
     x490 c_e_x4723_ -1
     x490 c_u_x5056_ -1
     x490 c_u_x5575_ -1
     x490 c_u_x5641_ -1
     x490 c_u_x5792_ -1
     x491 c_e_x4723_ -1
     x491 c_u_x5058_ -1
     x491 c_u_x5517_ -1
     x491 c_u_x5575_ -1
     x491 c_u_x5756_ -1
     x492 c_e_x4723_ -1
     x492 c_u_x5080_ -1
     x492 c_u_x5546_ -1
     x492 c_u_x5612_ -1
     x493 c_e_x4723_ -1
     x493 c_u_x5082_ -1
     x493 c_u_x5612_ -1
     x493 c_u_x5698_ -1
     x493 c_u_x5758_ -1
     x494 c_e_x4723_ -1
     x494 c_u_x5084_ -1
     x494 c_u_x5532_ -1
     x494 c_u_x5707_ -1
     x494 c_u_x5758_ -1
     x495 c_e_x4723_ -1
     x495 c_u_x5086_ -1
     x495 c_u_x5519_ -1
     x495 c_u_x5707_ -1
     x496 c_e_x4723_ -1
     x496 c_u_x4968_ -1
     x496 c_u_x5534_ -1
     x496 c_u_x5577_ -1
     x496 c_u_x5761_ -1
     x496 c_u_x5785_ -1
     x496 c_u_x5831_ -1
     x497 c_e_x4725_ -1
     x497 c_u_x4996_ -1
     x497 c_u_x5550_ -1
     x497 c_u_x5656_ -1
     x497 c_u_x5736_ -1
     x497 c_u_x5782_ -1
     x498 c_e_x4725_ -1
     x498 c_u_x4998_ -1
     x498 c_u_x5468_ -1
     x498 c_u_x5782_ -1
     x498 c_u_x5831_ -1
     x499 c_e_x4725_ -1
     x499 c_u_x5000_ -1
     x499 c_u_x5446_ -1
     x499 c_u_x5461_ -1
     x499 c_u_x5571_ -1
     x499 c_u_x5577_ -1
     x500 c_e_x4725_ -1
     x500 c_u_x5024_ -1
     x500 c_u_x5453_ -1
     x500 c_u_x5492_ -1
     x500 c_u_x5593_ -1
     x500 c_u_x5605_ -1
     x500 c_u_x5651_ -1
     x501 c_e_x4725_ -1
     x501 c_u_x5026_ -1
     x501 c_u_x5453_ -1
     x501 c_u_x5550_ -1
     x501 c_u_x5686_ -1
     x501 c_u_x5790_ -1
     x502 c_e_x4725_ -1
     x502 c_u_x5028_ -1
     x502 c_u_x5468_ -1
     x502 c_u_x5503_ -1
     x502 c_u_x5568_ -1
     x502 c_u_x5727_ -1
     x502 c_u_x5790_ -1
     x503 c_e_x4725_ -1
     x503 c_u_x5030_ -1
     x503 c_u_x5503_ -1
     x503 c_u_x5552_ -1
     x503 c_u_x5571_ -1
     x503 c_u_x5727_ -1
     x503 c_u_x5754_ -1
     x503 c_u_x5792_ -1
     x504 c_e_x4725_ -1
     x504 c_u_x5032_ -1
     x504 c_u_x5517_ -1
     x504 c_u_x5522_ -1
     x504 c_u_x5552_ -1
     x504 c_u_x5676_ -1
     x504 c_u_x5754_ -1
     x505 c_e_x4725_ -1
     x505 c_u_x5048_ -1
     x505 c_u_x5635_ -1
     x506 c_e_x4725_ -1
     x506 c_u_x5050_ -1
     x506 c_u_x5605_ -1
     x506 c_u_x5635_ -1
     x506 c_u_x5734_ -1
     x507 c_e_x4725_ -1
     x507 c_u_x5052_ -1
     x507 c_u_x5486_ -1
     x507 c_u_x5686_ -1
     x507 c_u_x5734_ -1
     x508 c_e_x4725_ -1
     x508 c_u_x5054_ -1
     x508 c_u_x5486_ -1
     x508 c_u_x5568_ -1
     x508 c_u_x5641_ -1
     x509 c_e_x4725_ -1
     x509 c_u_x5056_ -1
     x509 c_u_x5575_ -1
     x509 c_u_x5641_ -1
     x509 c_u_x5792_ -1
     x510 c_e_x4725_ -1
     x510 c_u_x5058_ -1
     x510 c_u_x5517_ -1
     x510 c_u_x5575_ -1
     x510 c_u_x5756_ -1
     x511 c_e_x4725_ -1
     x511 c_u_x5080_ -1
     x511 c_u_x5546_ -1
     x511 c_u_x5612_ -1
     x512 c_e_x4725_ -1
     x512 c_u_x5082_ -1
     x512 c_u_x5612_ -1
     x512 c_u_x5698_ -1
     x512 c_u_x5758_ -1
     x513 c_e_x4725_ -1
     x513 c_u_x5084_ -1
     x513 c_u_x5532_ -1
     x513 c_u_x5707_ -1
     x513 c_u_x5758_ -1
     x514 c_e_x4725_ -1
     x514 c_u_x5086_ -1
     x514 c_u_x5519_ -1
     x514 c_u_x5707_ -1
     x515 c_e_x4725_ -1
     x515 c_u_x5088_ -1
     x515 c_u_x5519_ -1
     x516 c_e_x4725_ -1
     x516 c_u_x5112_ -1
     x516 c_u_x5546_ -1
     x516 c_u_x5714_ -1
     x516 c_u_x5749_ -1
     x516 c_u_x5827_ -1
     x517 c_e_x4725_ -1
     x517 c_u_x5114_ -1
     x517 c_u_x5494_ -1
     x517 c_u_x5698_ -1
     x517 c_u_x5714_ -1
     x517 c_u_x5716_ -1
     x517 c_u_x5749_ -1
     x518 c_e_x4725_ -1
     x518 c_u_x5116_ -1
     x518 c_u_x5494_ -1
     x518 c_u_x5532_ -1
     x519 c_e_x4725_ -1
     x519 c_u_x5118_ -1
     x519 c_u_x5507_ -1
     x519 c_u_x5607_ -1
     x520 c_e_x4725_ -1
     x520 c_u_x5152_ -1
     x520 c_u_x5455_ -1
     x521 c_e_x4727_ -1
     x521 c_u_x4996_ -1
     x521 c_u_x5550_ -1
     x521 c_u_x5656_ -1
     x521 c_u_x5736_ -1
     x521 c_u_x5782_ -1
     x522 c_e_x4727_ -1
     x522 c_u_x5022_ -1
     x522 c_u_x5501_ -1
     x522 c_u_x5542_ -1
     x522 c_u_x5593_ -1
     x523 c_e_x4727_ -1
     x523 c_u_x5024_ -1
     x523 c_u_x5453_ -1
     x523 c_u_x5492_ -1
     x523 c_u_x5593_ -1
     x523 c_u_x5605_ -1
     x523 c_u_x5651_ -1
     x524 c_e_x4727_ -1
     x524 c_u_x5026_ -1
     x524 c_u_x5453_ -1
     x524 c_u_x5550_ -1
     x524 c_u_x5686_ -1
     x524 c_u_x5790_ -1
     x525 c_e_x4727_ -1
     x525 c_u_x5028_ -1
     x525 c_u_x5468_ -1
     x525 c_u_x5503_ -1
     x525 c_u_x5568_ -1
     x525 c_u_x5727_ -1
     x525 c_u_x5790_ -1
     x526 c_e_x4727_ -1
     x526 c_u_x5048_ -1
     x526 c_u_x5635_ -1
     x527 c_e_x4727_ -1
     x527 c_u_x5050_ -1
     x527 c_u_x5605_ -1
     x527 c_u_x5635_ -1
     x527 c_u_x5734_ -1
     x528 c_e_x4727_ -1
     x528 c_u_x5052_ -1
     x528 c_u_x5486_ -1
     x528 c_u_x5686_ -1
     x528 c_u_x5734_ -1
     x529 c_e_x4727_ -1
     x529 c_u_x5054_ -1
     x529 c_u_x5486_ -1
     x529 c_u_x5568_ -1
     x529 c_u_x5641_ -1
     x530 c_e_x4727_ -1
     x530 c_u_x5056_ -1
     x530 c_u_x5575_ -1
     x530 c_u_x5641_ -1
     x530 c_u_x5792_ -1
     x531 c_e_x4727_ -1
     x531 c_u_x5078_ -1
     x531 c_u_x5743_ -1
     x531 c_u_x5813_ -1
     x532 c_e_x4727_ -1
     x532 c_u_x5080_ -1
     x532 c_u_x5546_ -1
     x532 c_u_x5612_ -1
     x533 c_e_x4727_ -1
     x533 c_u_x5082_ -1
     x533 c_u_x5612_ -1
     x533 c_u_x5698_ -1
     x533 c_u_x5758_ -1
     x534 c_e_x4727_ -1
     x534 c_u_x5084_ -1
     x534 c_u_x5532_ -1
     x534 c_u_x5707_ -1
     x534 c_u_x5758_ -1
     x535 c_e_x4727_ -1
     x535 c_u_x5086_ -1
     x535 c_u_x5519_ -1
     x535 c_u_x5707_ -1
     x536 c_e_x4727_ -1
     x536 c_u_x5110_ -1
     x536 c_u_x5813_ -1
     x536 c_u_x5827_ -1
     x537 c_e_x4727_ -1
     x537 c_u_x5112_ -1
     x537 c_u_x5546_ -1
     x537 c_u_x5749_ -1
     x537 c_u_x5827_ -1
     x538 c_e_x4727_ -1
     x538 c_u_x5114_ -1
     x538 c_u_x5494_ -1
     x538 c_u_x5698_ -1
     x538 c_u_x5714_ -1
     x538 c_u_x5716_ -1
     x538 c_u_x5749_ -1
     x539 c_e_x4727_ -1
     x539 c_u_x5116_ -1
     x539 c_u_x5494_ -1
     x539 c_u_x5532_ -1
     x540 c_e_x4727_ -1
     x540 c_u_x5118_ -1
     x540 c_u_x5507_ -1
     x540 c_u_x5607_ -1
     x541 c_e_x4727_ -1
     x541 c_u_x5148_ -1
     x541 c_u_x5797_ -1
     x542 c_e_x4727_ -1
     x542 c_u_x5150_ -1
     x542 c_u_x5455_ -1
     x542 c_u_x5716_ -1
     x542 c_u_x5797_ -1
     x543 c_e_x4727_ -1
     x543 c_u_x5152_ -1
     x543 c_u_x5455_ -1
     x544 c_e_x4729_ -1
     x544 c_u_x5022_ -1
     x544 c_u_x5501_ -1
     x544 c_u_x5542_ -1
     x544 c_u_x5593_ -1
     x545 c_e_x4729_ -1
     x545 c_u_x5024_ -1
     x545 c_u_x5453_ -1
     x545 c_u_x5492_ -1
     x545 c_u_x5593_ -1
     x545 c_u_x5605_ -1
     x545 c_u_x5651_ -1
     x546 c_e_x4729_ -1
     x546 c_u_x5026_ -1
     x546 c_u_x5453_ -1
     x546 c_u_x5550_ -1
     x546 c_u_x5686_ -1
     x546 c_u_x5790_ -1
     x547 c_e_x4729_ -1
     x547 c_u_x5046_ -1
     x547 c_u_x5445_ -1
     x547 c_u_x5695_ -1
     x548 c_e_x4729_ -1
     x548 c_u_x5048_ -1
     x548 c_u_x5635_ -1
     x549 c_e_x4729_ -1
     x549 c_u_x5050_ -1
     x549 c_u_x5605_ -1
     x549 c_u_x5635_ -1
     x549 c_u_x5734_ -1
     x550 c_e_x4729_ -1
     x550 c_u_x5052_ -1
     x550 c_u_x5486_ -1
     x550 c_u_x5686_ -1
     x550 c_u_x5734_ -1
     x551 c_e_x4729_ -1
     x551 c_u_x5054_ -1
     x551 c_u_x5486_ -1
     x551 c_u_x5568_ -1
     x551 c_u_x5641_ -1
     x552 c_e_x4729_ -1
     x552 c_u_x5076_ -1
     x552 c_u_x5445_ -1
     x552 c_u_x5743_ -1
     x553 c_e_x4729_ -1
     x553 c_u_x5078_ -1
     x553 c_u_x5743_ -1
     x553 c_u_x5813_ -1
     x554 c_e_x4729_ -1
     x554 c_u_x5080_ -1
     x554 c_u_x5546_ -1
     x554 c_u_x5612_ -1
     x555 c_e_x4729_ -1
     x555 c_u_x5082_ -1
     x555 c_u_x5612_ -1
     x555 c_u_x5698_ -1
     x555 c_u_x5758_ -1
     x556 c_e_x4729_ -1
     x556 c_u_x5084_ -1
     x556 c_u_x5532_ -1
     x556 c_u_x5707_ -1
     x556 c_u_x5758_ -1
     x557 c_e_x4729_ -1
     x557 c_u_x5108_ -1
     x557 c_u_x5654_ -1
     x558 c_e_x4729_ -1
     x558 c_u_x5110_ -1
     x558 c_u_x5813_ -1
     x558 c_u_x5827_ -1
     x559 c_e_x4729_ -1
     x559 c_u_x5112_ -1
     x559 c_u_x5546_ -1
     x559 c_u_x5749_ -1
     x559 c_u_x5827_ -1
     x560 c_e_x4729_ -1
     x560 c_u_x5114_ -1
     x560 c_u_x5494_ -1
     x560 c_u_x5698_ -1
     x560 c_u_x5714_ -1
     x560 c_u_x5716_ -1
     x560 c_u_x5749_ -1
     x561 c_e_x4729_ -1
     x561 c_u_x5116_ -1
     x561 c_u_x5494_ -1
     x561 c_u_x5532_ -1
     x562 c_e_x4729_ -1
     x562 c_u_x5144_ -1
     x563 c_e_x4729_ -1
     x563 c_u_x5146_ -1
     x564 c_e_x4729_ -1
     x564 c_u_x5148_ -1
     x564 c_u_x5797_ -1
     x565 c_e_x4729_ -1
     x565 c_u_x5150_ -1
     x565 c_u_x5455_ -1
     x565 c_u_x5716_ -1
     x565 c_u_x5797_ -1
     x566 c_e_x4729_ -1
     x566 c_u_x5152_ -1
     x566 c_u_x5455_ -1
     x567 c_e_x4729_ -1
     x567 c_u_x5184_ -1
     x568 x4687 0.00056008495604438534
     x568 c_e_x4731_ -1
     x569 c_e_x4731_ -1
     x569 c_u_x5046_ -1
     x569 c_u_x5445_ -1
     x569 c_u_x5695_ -1
     x570 c_e_x4731_ -1
     x570 c_u_x5048_ -1
     x570 c_u_x5635_ -1
     x571 c_e_x4731_ -1
     x571 c_u_x5050_ -1
     x571 c_u_x5605_ -1
     x571 c_u_x5635_ -1
     x571 c_u_x5734_ -1
     x572 c_e_x4731_ -1
     x572 c_u_x5052_ -1
     x572 c_u_x5486_ -1
     x572 c_u_x5686_ -1
     x572 c_u_x5734_ -1
     x573 x4687 0.00056008495604438534
     x573 c_e_x4731_ -1
     x574 c_e_x4731_ -1
     x574 c_u_x5076_ -1
     x574 c_u_x5445_ -1
     x574 c_u_x5743_ -1
     x575 c_e_x4731_ -1
     x575 c_u_x5078_ -1
     x575 c_u_x5743_ -1
     x576 c_e_x4731_ -1
     x576 c_u_x5080_ -1
     x576 c_u_x5546_ -1
     x576 c_u_x5612_ -1
     x577 c_e_x4731_ -1
     x577 c_u_x5082_ -1
     x577 c_u_x5612_ -1
     x577 c_u_x5698_ -1
     x577 c_u_x5758_ -1
     x578 x4687 0.00056008495604438534
     x578 c_e_x4731_ -1
     x578 c_u_x5654_ -1
     x579 c_e_x4731_ -1
     x579 c_u_x5108_ -1
     x579 c_u_x5654_ -1
     x580 c_e_x4731_ -1
     x580 c_u_x5110_ -1
     x580 c_u_x5813_ -1
     x580 c_u_x5827_ -1
     x581 c_e_x4731_ -1
     x581 c_u_x5112_ -1
     x581 c_u_x5546_ -1
     x581 c_u_x5749_ -1
     x581 c_u_x5827_ -1
     x582 c_e_x4731_ -1
     x582 c_u_x5114_ -1
     x582 c_u_x5494_ -1
     x582 c_u_x5698_ -1
     x582 c_u_x5714_ -1
     x582 c_u_x5716_ -1
     x582 c_u_x5749_ -1
     x583 x4687 0.00056008495604438534
     x583 c_e_x4731_ -1
     x584 c_e_x4731_ -1
     x584 c_u_x5144_ -1
     x585 c_e_x4731_ -1
     x585 c_u_x5146_ -1
     x586 c_e_x4731_ -1
     x586 c_u_x5148_ -1
     x586 c_u_x5797_ -1
     x587 c_e_x4731_ -1
     x587 c_u_x5150_ -1
     x587 c_u_x5455_ -1
     x587 c_u_x5716_ -1
     x587 c_u_x5797_ -1
     x588 x4687 1.8423847238302142e-05
     x588 c_e_x4731_ -1
     x589 x4687 1.8423847238302142e-05
     x589 c_e_x4731_ -1
     x590 c_e_x4731_ -1
     x590 c_u_x5184_ -1
     x591 c_e_x4733_ -1
     x591 c_u_x5026_ -1
     x591 c_u_x5453_ -1
     x591 c_u_x5550_ -1
     x591 c_u_x5686_ -1
     x591 c_u_x5790_ -1
     x592 c_e_x4733_ -1
     x592 c_u_x5028_ -1
     x592 c_u_x5468_ -1
     x592 c_u_x5503_ -1
     x592 c_u_x5568_ -1
     x592 c_u_x5727_ -1
     x592 c_u_x5790_ -1
     x593 c_e_x4733_ -1
     x593 c_u_x5030_ -1
     x593 c_u_x5503_ -1
     x593 c_u_x5552_ -1
     x593 c_u_x5571_ -1
     x593 c_u_x5727_ -1
     x593 c_u_x5754_ -1
     x593 c_u_x5792_ -1
     x594 c_e_x4733_ -1
     x594 c_u_x5032_ -1
     x594 c_u_x5517_ -1
     x594 c_u_x5522_ -1
     x594 c_u_x5552_ -1
     x594 c_u_x5676_ -1
     x594 c_u_x5754_ -1
     x595 c_e_x4733_ -1
     x595 c_u_x5050_ -1
     x595 c_u_x5605_ -1
     x595 c_u_x5635_ -1
     x595 c_u_x5734_ -1
     x596 c_e_x4733_ -1
     x596 c_u_x5052_ -1
     x596 c_u_x5486_ -1
     x596 c_u_x5686_ -1
     x596 c_u_x5734_ -1
     x597 c_e_x4733_ -1
     x597 c_u_x5054_ -1
     x597 c_u_x5486_ -1
     x597 c_u_x5568_ -1
     x597 c_u_x5641_ -1
     x598 c_e_x4733_ -1
     x598 c_u_x5056_ -1
     x598 c_u_x5575_ -1
     x598 c_u_x5641_ -1
     x598 c_u_x5792_ -1
     x599 c_e_x4733_ -1
     x599 c_u_x5058_ -1
     x599 c_u_x5517_ -1
     x599 c_u_x5575_ -1
     x599 c_u_x5756_ -1
     x600 c_e_x4733_ -1
     x600 c_u_x5060_ -1
     x600 c_u_x5440_ -1
     x600 c_u_x5625_ -1
     x600 c_u_x5756_ -1
     x601 c_e_x4733_ -1
     x601 c_u_x5080_ -1
     x601 c_u_x5546_ -1
     x601 c_u_x5612_ -1
     x602 c_e_x4733_ -1
     x602 c_u_x5082_ -1
     x602 c_u_x5612_ -1
     x602 c_u_x5698_ -1
     x602 c_u_x5758_ -1
     x603 c_e_x4733_ -1
     x603 c_u_x5084_ -1
     x603 c_u_x5532_ -1
     x603 c_u_x5707_ -1
     x603 c_u_x5758_ -1
     x604 c_e_x4733_ -1
     x604 c_u_x5086_ -1
     x604 c_u_x5519_ -1
     x604 c_u_x5707_ -1
     x605 c_e_x4733_ -1
     x605 c_u_x5088_ -1
     x605 c_u_x5519_ -1
     x606 c_e_x4733_ -1
     x606 c_u_x5090_ -1
     x606 c_u_x5625_ -1
     x606 c_u_x5637_ -1
     x607 c_e_x4733_ -1
     x607 c_u_x5114_ -1
     x607 c_u_x5494_ -1
     x607 c_u_x5698_ -1
     x607 c_u_x5714_ -1
     x607 c_u_x5716_ -1
     x607 c_u_x5749_ -1
     x608 c_e_x4733_ -1
     x608 c_u_x5116_ -1
     x608 c_u_x5494_ -1
     x608 c_u_x5532_ -1
     x609 c_e_x4733_ -1
     x609 c_u_x5118_ -1
     x609 c_u_x5507_ -1
     x609 c_u_x5607_ -1
     x610 c_e_x4733_ -1
     x610 c_u_x5120_ -1
     x610 c_u_x5507_ -1
     x611 c_e_x4733_ -1
     x611 c_u_x5122_ -1
     x611 c_u_x5538_ -1
     x612 c_e_x4733_ -1
     x612 c_u_x5150_ -1
     x612 c_u_x5455_ -1
     x612 c_u_x5716_ -1
     x612 c_u_x5797_ -1
     x613 c_e_x4733_ -1
     x613 c_u_x5152_ -1
     x613 c_u_x5455_ -1
     x614 c_e_x4733_ -1
     x614 c_u_x5154_ -1
     x614 c_u_x5536_ -1
     x614 c_u_x5607_ -1
     x615 c_e_x4733_ -1
     x615 c_u_x5156_ -1
     x615 c_u_x5536_ -1
     x615 c_u_x5555_ -1
     x616 c_e_x4735_ -1
     x616 c_u_x5028_ -1
     x616 c_u_x5468_ -1
     x616 c_u_x5503_ -1
     x616 c_u_x5568_ -1
     x616 c_u_x5727_ -1
     x616 c_u_x5790_ -1
     x617 c_e_x4735_ -1
     x617 c_u_x5030_ -1
     x617 c_u_x5503_ -1
     x617 c_u_x5552_ -1
     x617 c_u_x5571_ -1
     x617 c_u_x5727_ -1
     x617 c_u_x5754_ -1
     x617 c_u_x5792_ -1
     x618 c_e_x4735_ -1
     x618 c_u_x5032_ -1
     x618 c_u_x5517_ -1
     x618 c_u_x5522_ -1
     x618 c_u_x5676_ -1
     x618 c_u_x5754_ -1
     x619 c_e_x4735_ -1
     x619 c_u_x5034_ -1
     x619 c_u_x5440_ -1
     x619 c_u_x5505_ -1
     x619 c_u_x5633_ -1
     x619 c_u_x5676_ -1
     x619 c_u_x5709_ -1
     x619 c_u_x5739_ -1
     x619 c_u_x5747_ -1
     x620 c_e_x4735_ -1
     x620 c_u_x5054_ -1
     x620 c_u_x5486_ -1
     x620 c_u_x5568_ -1
     x620 c_u_x5641_ -1
     x621 c_e_x4735_ -1
     x621 c_u_x5056_ -1
     x621 c_u_x5575_ -1
     x621 c_u_x5641_ -1
     x621 c_u_x5792_ -1
     x622 c_e_x4735_ -1
     x622 c_u_x5058_ -1
     x622 c_u_x5517_ -1
     x622 c_u_x5575_ -1
     x622 c_u_x5756_ -1
     x623 c_e_x4735_ -1
     x623 c_u_x5060_ -1
     x623 c_u_x5440_ -1
     x623 c_u_x5625_ -1
     x623 c_u_x5756_ -1
     x624 c_e_x4735_ -1
     x624 c_u_x5082_ -1
     x624 c_u_x5612_ -1
     x624 c_u_x5698_ -1
     x624 c_u_x5758_ -1
     x625 c_e_x4735_ -1
     x625 c_u_x5084_ -1
     x625 c_u_x5532_ -1
     x625 c_u_x5707_ -1
     x625 c_u_x5758_ -1
     x626 c_e_x4735_ -1
     x626 c_u_x5086_ -1
     x626 c_u_x5519_ -1
     x626 c_u_x5707_ -1
     x627 c_e_x4735_ -1
     x627 c_u_x5088_ -1
     x627 c_u_x5519_ -1
     x628 c_e_x4735_ -1
     x628 c_u_x5090_ -1
     x628 c_u_x5625_ -1
     x628 c_u_x5637_ -1
     x629 c_e_x4735_ -1
     x629 c_u_x5092_ -1
     x629 c_u_x5540_ -1
     x629 c_u_x5637_ -1
     x629 c_u_x5778_ -1
     x630 c_e_x4735_ -1
     x630 c_u_x5114_ -1
     x630 c_u_x5494_ -1
     x630 c_u_x5698_ -1
     x630 c_u_x5714_ -1
     x630 c_u_x5716_ -1
     x630 c_u_x5749_ -1
     x631 c_e_x4735_ -1
     x631 c_u_x5116_ -1
     x631 c_u_x5494_ -1
     x631 c_u_x5532_ -1
     x632 c_e_x4735_ -1
     x632 c_u_x5118_ -1
     x632 c_u_x5507_ -1
     x632 c_u_x5607_ -1
     x633 c_e_x4735_ -1
     x633 c_u_x5120_ -1
     x633 c_u_x5507_ -1
     x634 c_e_x4735_ -1
     x634 c_u_x5122_ -1
     x634 c_u_x5538_ -1
     x635 c_e_x4735_ -1
     x635 c_u_x5124_ -1
     x635 c_u_x5538_ -1
     x636 c_e_x4735_ -1
     x636 c_u_x5152_ -1
     x636 c_u_x5455_ -1
     x637 c_e_x4735_ -1
     x637 c_u_x5154_ -1
     x637 c_u_x5536_ -1
     x637 c_u_x5607_ -1
     x638 c_e_x4735_ -1
     x638 c_u_x5156_ -1
     x638 c_u_x5536_ -1
     x638 c_u_x5555_ -1
     x639 c_e_x4735_ -1
     x639 c_u_x5158_ -1
     x639 c_u_x5555_ -1
     x640 c_e_x4735_ -1
     x640 c_u_x5186_ -1
     x640 c_u_x5460_ -1
     x641 c_e_x4735_ -1
     x641 c_u_x5188_ -1
     x641 c_u_x5460_ -1
     x641 c_u_x5514_ -1
     x642 c_e_x4737_ -1
     x642 c_u_x5056_ -1
     x642 c_u_x5575_ -1
     x642 c_u_x5641_ -1
     x642 c_u_x5792_ -1
     x643 c_e_x4737_ -1
     x643 c_u_x5058_ -1
     x643 c_u_x5517_ -1
     x643 c_u_x5575_ -1
     x643 c_u_x5756_ -1
     x644 c_e_x4737_ -1
     x644 c_u_x5060_ -1
     x644 c_u_x5440_ -1
     x644 c_u_x5625_ -1
     x644 c_u_x5756_ -1
     x645 c_e_x4737_ -1
     x645 c_u_x5062_ -1
     x645 c_u_x5540_ -1
     x645 c_u_x5617_ -1
     x646 c_e_x4737_ -1
     x646 c_u_x5084_ -1
     x646 c_u_x5532_ -1
     x646 c_u_x5707_ -1
     x646 c_u_x5758_ -1
     x647 c_e_x4737_ -1
     x647 c_u_x5086_ -1
     x647 c_u_x5519_ -1
     x647 c_u_x5707_ -1
     x648 c_e_x4737_ -1
     x648 c_u_x5088_ -1
     x648 c_u_x5519_ -1
     x649 c_e_x4737_ -1
     x649 c_u_x5090_ -1
     x649 c_u_x5625_ -1
     x649 c_u_x5637_ -1
     x650 c_e_x4737_ -1
     x650 c_u_x5092_ -1
     x650 c_u_x5540_ -1
     x650 c_u_x5637_ -1
     x650 c_u_x5778_ -1
     x651 c_e_x4737_ -1
     x651 c_u_x5094_ -1
     x651 c_u_x5524_ -1
     x651 c_u_x5778_ -1
     x652 c_e_x4737_ -1
     x652 c_u_x5116_ -1
     x652 c_u_x5494_ -1
     x652 c_u_x5532_ -1
     x653 c_e_x4737_ -1
     x653 c_u_x5118_ -1
     x653 c_u_x5507_ -1
     x653 c_u_x5607_ -1
     x654 c_e_x4737_ -1
     x654 c_u_x5120_ -1
     x654 c_u_x5507_ -1
     x655 c_e_x4737_ -1
     x655 c_u_x5122_ -1
     x655 c_u_x5538_ -1
     x656 c_e_x4737_ -1
     x656 c_u_x5124_ -1
     x656 c_u_x5538_ -1
     x657 c_e_x4737_ -1
     x657 c_u_x5126_ -1
     x657 c_u_x5645_ -1
     x657 c_u_x5670_ -1
     x657 c_u_x5738_ -1
     x658 c_e_x4737_ -1
     x658 c_u_x5152_ -1
     x658 c_u_x5455_ -1
     x659 c_e_x4737_ -1
     x659 c_u_x5154_ -1
     x659 c_u_x5536_ -1
     x659 c_u_x5607_ -1
     x660 c_e_x4737_ -1
     x660 c_u_x5156_ -1
     x660 c_u_x5536_ -1
     x660 c_u_x5555_ -1
     x661 c_e_x4737_ -1
     x661 c_u_x5158_ -1
     x661 c_u_x5555_ -1
     x662 c_e_x4737_ -1
     x662 c_u_x5160_ -1
     x662 c_u_x5822_ -1
     x663 c_e_x4737_ -1
     x663 c_u_x5186_ -1
     x663 c_u_x5460_ -1
     x664 c_e_x4737_ -1
     x664 c_u_x5188_ -1
     x664 c_u_x5460_ -1
     x664 c_u_x5514_ -1
     x665 c_e_x4737_ -1
     x665 c_u_x5190_ -1
     x665 c_u_x5514_ -1
     x666 c_e_x4737_ -1
     x666 c_u_x5192_ -1
     x666 c_u_x5822_ -1
     x667 c_e_x4739_ -1
     x667 c_u_x4865_ -1
     x667 c_u_x5484_ -1
     x667 c_u_x5521_ -1
     x667 c_u_x5689_ -1
     x667 c_u_x5776_ -1
     x668 c_e_x4739_ -1
     x668 c_u_x4866_ -1
     x668 c_u_x5484_ -1
     x668 c_u_x5510_ -1
     x668 c_u_x5629_ -1
     x669 c_e_x4739_ -1
     x669 c_u_x4882_ -1
     x669 c_u_x5569_ -1
     x669 c_u_x5623_ -1
     x669 c_u_x5632_ -1
     x669 c_u_x5730_ -1
     x670 c_e_x4739_ -1
     x670 c_u_x4883_ -1
     x670 c_u_x5498_ -1
     x670 c_u_x5499_ -1
     x670 c_u_x5569_ -1
     x670 c_u_x5667_ -1
     x670 c_u_x5689_ -1
     x670 c_u_x5731_ -1
     x670 c_u_x5776_ -1
     x671 c_e_x4739_ -1
     x671 c_u_x4884_ -1
     x671 c_u_x5443_ -1
     x671 c_u_x5499_ -1
     x671 c_u_x5599_ -1
     x672 c_e_x4739_ -1
     x672 c_u_x4885_ -1
     x672 c_u_x5599_ -1
     x672 c_u_x5762_ -1
     x672 c_u_x5783_ -1
     x673 c_e_x4739_ -1
     x673 c_u_x4909_ -1
     x673 c_u_x5451_ -1
     x673 c_u_x5520_ -1
     x673 c_u_x5578_ -1
     x673 c_u_x5649_ -1
     x674 c_e_x4739_ -1
     x674 c_u_x4910_ -1
     x674 c_u_x5578_ -1
     x674 c_u_x5701_ -1
     x674 c_u_x5730_ -1
     x674 c_u_x5815_ -1
     x675 c_e_x4739_ -1
     x675 c_u_x4911_ -1
     x675 c_u_x5450_ -1
     x675 c_u_x5498_ -1
     x675 c_u_x5701_ -1
     x675 c_u_x5731_ -1
     x675 c_u_x5828_ -1
     x676 c_e_x4739_ -1
     x676 c_u_x4912_ -1
     x676 c_u_x5443_ -1
     x676 c_u_x5449_ -1
     x676 c_u_x5450_ -1
     x676 c_u_x5600_ -1
     x676 c_u_x5799_ -1
     x677 c_e_x4739_ -1
     x677 c_u_x4913_ -1
     x677 c_u_x5600_ -1
     x677 c_u_x5603_ -1
     x677 c_u_x5660_ -1
     x678 c_e_x4739_ -1
     x678 c_u_x4914_ -1
     x678 c_u_x5562_ -1
     x679 c_e_x4739_ -1
     x679 c_u_x4937_ -1
     x679 c_u_x5451_ -1
     x679 c_u_x5456_ -1
     x679 c_u_x5652_ -1
     x680 c_e_x4739_ -1
     x680 c_u_x4938_ -1
     x680 c_u_x5620_ -1
     x680 c_u_x5815_ -1
     x680 c_u_x5819_ -1
     x681 c_e_x4739_ -1
     x681 c_u_x4939_ -1
     x681 c_u_x5495_ -1
     x681 c_u_x5594_ -1
     x681 c_u_x5620_ -1
     x681 c_u_x5828_ -1
     x682 c_e_x4739_ -1
     x682 c_u_x4940_ -1
     x682 c_u_x5437_ -1
     x682 c_u_x5449_ -1
     x682 c_u_x5594_ -1
     x682 c_u_x5648_ -1
     x682 c_u_x5719_ -1
     x682 c_u_x5799_ -1
     x682 c_u_x5836_ -1
     x683 c_e_x4739_ -1
     x683 c_u_x4941_ -1
     x683 c_u_x5603_ -1
     x683 c_u_x5648_ -1
     x683 c_u_x5717_ -1
     x683 c_u_x5825_ -1
     x683 c_u_x5836_ -1
     x684 c_e_x4739_ -1
     x684 c_u_x4942_ -1
     x684 c_u_x5562_ -1
     x684 c_u_x5626_ -1
     x684 c_u_x5717_ -1
     x685 c_e_x4739_ -1
     x685 c_u_x4969_ -1
     x685 c_u_x5446_ -1
     x685 c_u_x5718_ -1
     x685 c_u_x5761_ -1
     x685 c_u_x5819_ -1
     x685 c_u_x5820_ -1
     x686 c_e_x4739_ -1
     x686 c_u_x4970_ -1
     x686 c_u_x5495_ -1
     x686 c_u_x5668_ -1
     x686 c_u_x5718_ -1
     x686 c_u_x5752_ -1
     x687 c_e_x4739_ -1
     x687 c_u_x4971_ -1
     x687 c_u_x5437_ -1
     x687 c_u_x5438_ -1
     x687 c_u_x5752_ -1
     x687 c_u_x5788_ -1
     x688 c_e_x4739_ -1
     x688 c_u_x4972_ -1
     x688 c_u_x5438_ -1
     x688 c_u_x5515_ -1
     x688 c_u_x5581_ -1
     x688 c_u_x5825_ -1
     x689 c_e_x4739_ -1
     x689 c_u_x5001_ -1
     x689 c_u_x5461_ -1
     x689 c_u_x5522_ -1
     x689 c_u_x5668_ -1
     x689 c_u_x5795_ -1
     x690 c_e_x4739_ -1
     x690 c_u_x5002_ -1
     x690 c_u_x5633_ -1
     x690 c_u_x5739_ -1
     x690 c_u_x5788_ -1
     x690 c_u_x5795_ -1
     x691 c_e_x4741_ -1
     x691 c_u_x4883_ -1
     x691 c_u_x5498_ -1
     x691 c_u_x5499_ -1
     x691 c_u_x5569_ -1
     x691 c_u_x5667_ -1
     x691 c_u_x5689_ -1
     x691 c_u_x5731_ -1
     x691 c_u_x5776_ -1
     x692 c_e_x4741_ -1
     x692 c_u_x4884_ -1
     x692 c_u_x5443_ -1
     x692 c_u_x5499_ -1
     x692 c_u_x5599_ -1
     x693 c_e_x4741_ -1
     x693 c_u_x4885_ -1
     x693 c_u_x5599_ -1
     x693 c_u_x5762_ -1
     x693 c_u_x5783_ -1
     x694 c_e_x4741_ -1
     x694 c_u_x4886_ -1
     x694 c_u_x5544_ -1
     x694 c_u_x5608_ -1
     x694 c_u_x5762_ -1
     x695 c_e_x4741_ -1
     x695 c_u_x4910_ -1
     x695 c_u_x5578_ -1
     x695 c_u_x5701_ -1
     x695 c_u_x5730_ -1
     x695 c_u_x5815_ -1
     x696 c_e_x4741_ -1
     x696 c_u_x4911_ -1
     x696 c_u_x5450_ -1
     x696 c_u_x5498_ -1
     x696 c_u_x5701_ -1
     x696 c_u_x5828_ -1
     x697 c_e_x4741_ -1
     x697 c_u_x4912_ -1
     x697 c_u_x5443_ -1
     x697 c_u_x5449_ -1
     x697 c_u_x5450_ -1
     x697 c_u_x5600_ -1
     x697 c_u_x5799_ -1
     x698 c_e_x4741_ -1
     x698 c_u_x4913_ -1
     x698 c_u_x5600_ -1
     x698 c_u_x5603_ -1
     x698 c_u_x5660_ -1
     x699 c_e_x4741_ -1
     x699 c_u_x4914_ -1
     x699 c_u_x5562_ -1
     x700 c_e_x4741_ -1
     x700 c_u_x4916_ -1
     x700 c_u_x5528_ -1
     x700 c_u_x5678_ -1
     x700 c_u_x5712_ -1
     x701 c_e_x4741_ -1
     x701 c_u_x4938_ -1
     x701 c_u_x5620_ -1
     x701 c_u_x5815_ -1
     x701 c_u_x5819_ -1
     x702 c_e_x4741_ -1
     x702 c_u_x4939_ -1
     x702 c_u_x5495_ -1
     x702 c_u_x5594_ -1
     x702 c_u_x5620_ -1
     x702 c_u_x5828_ -1
     x703 c_e_x4741_ -1
     x703 c_u_x4940_ -1
     x703 c_u_x5437_ -1
     x703 c_u_x5449_ -1
     x703 c_u_x5594_ -1
     x703 c_u_x5648_ -1
     x703 c_u_x5719_ -1
     x703 c_u_x5799_ -1
     x703 c_u_x5836_ -1
     x704 c_e_x4741_ -1
     x704 c_u_x4941_ -1
     x704 c_u_x5603_ -1
     x704 c_u_x5648_ -1
     x704 c_u_x5717_ -1
     x704 c_u_x5825_ -1
     x704 c_u_x5836_ -1
     x705 c_e_x4741_ -1
     x705 c_u_x4942_ -1
     x705 c_u_x5562_ -1
     x705 c_u_x5626_ -1
     x705 c_u_x5717_ -1
     x706 c_e_x4741_ -1
     x706 c_u_x4944_ -1
     x706 c_u_x5678_ -1
     x706 c_u_x5808_ -1
     x707 c_e_x4741_ -1
     x707 c_u_x4969_ -1
     x707 c_u_x5446_ -1
     x707 c_u_x5718_ -1
     x707 c_u_x5761_ -1
     x707 c_u_x5819_ -1
     x707 c_u_x5820_ -1
     x708 c_e_x4741_ -1
     x708 c_u_x4970_ -1
     x708 c_u_x5495_ -1
     x708 c_u_x5668_ -1
     x708 c_u_x5718_ -1
     x708 c_u_x5752_ -1
     x709 c_e_x4741_ -1
     x709 c_u_x4971_ -1
     x709 c_u_x5437_ -1
     x709 c_u_x5438_ -1
     x709 c_u_x5752_ -1
     x709 c_u_x5788_ -1
     x710 c_e_x4741_ -1
     x710 c_u_x4972_ -1
     x710 c_u_x5438_ -1
     x710 c_u_x5515_ -1
     x710 c_u_x5581_ -1
     x710 c_u_x5825_ -1
     x711 c_e_x4741_ -1
     x711 c_u_x4974_ -1
     x711 c_u_x5490_ -1
     x711 c_u_x5515_ -1
     x711 c_u_x5626_ -1
     x711 c_u_x5672_ -1
     x712 c_e_x4741_ -1
     x712 c_u_x4976_ -1
     x712 c_u_x5490_ -1
     x712 c_u_x5721_ -1
     x712 c_u_x5808_ -1
     x713 c_e_x4741_ -1
     x713 c_u_x5001_ -1
     x713 c_u_x5461_ -1
     x713 c_u_x5522_ -1
     x713 c_u_x5668_ -1
     x714 c_e_x4741_ -1
     x714 c_u_x5002_ -1
     x714 c_u_x5633_ -1
     x714 c_u_x5739_ -1
     x714 c_u_x5788_ -1
     x714 c_u_x5795_ -1
     x715 c_e_x4741_ -1
     x715 c_u_x5004_ -1
     x715 c_u_x5580_ -1
     x715 c_u_x5794_ -1
     x716 c_e_x4741_ -1
     x716 c_u_x5006_ -1
     x716 c_u_x5548_ -1
     x716 c_u_x5580_ -1
     x716 c_u_x5672_ -1
     x717 c_e_x4743_ -1
     x717 c_u_x4885_ -1
     x717 c_u_x5599_ -1
     x717 c_u_x5762_ -1
     x717 c_u_x5783_ -1
     x718 c_e_x4743_ -1
     x718 c_u_x4886_ -1
     x718 c_u_x5544_ -1
     x718 c_u_x5608_ -1
     x718 c_u_x5762_ -1
     x719 c_e_x4743_ -1
     x719 c_u_x4912_ -1
     x719 c_u_x5443_ -1
     x719 c_u_x5449_ -1
     x719 c_u_x5450_ -1
     x719 c_u_x5600_ -1
     x720 c_e_x4743_ -1
     x720 c_u_x4913_ -1
     x720 c_u_x5600_ -1
     x720 c_u_x5603_ -1
     x720 c_u_x5660_ -1
     x721 c_e_x4743_ -1
     x721 c_u_x4914_ -1
     x721 c_u_x5562_ -1
     x722 c_e_x4743_ -1
     x722 c_u_x4916_ -1
     x722 c_u_x5528_ -1
     x722 c_u_x5678_ -1
     x722 c_u_x5712_ -1
     x723 c_e_x4743_ -1
     x723 c_u_x4939_ -1
     x723 c_u_x5495_ -1
     x723 c_u_x5594_ -1
     x723 c_u_x5620_ -1
     x723 c_u_x5828_ -1
     x724 c_e_x4743_ -1
     x724 c_u_x4940_ -1
     x724 c_u_x5437_ -1
     x724 c_u_x5449_ -1
     x724 c_u_x5594_ -1
     x724 c_u_x5648_ -1
     x724 c_u_x5719_ -1
     x724 c_u_x5799_ -1
     x724 c_u_x5836_ -1
     x725 c_e_x4743_ -1
     x725 c_u_x4941_ -1
     x725 c_u_x5603_ -1
     x725 c_u_x5648_ -1
     x725 c_u_x5660_ -1
     x725 c_u_x5717_ -1
     x725 c_u_x5825_ -1
     x726 c_e_x4743_ -1
     x726 c_u_x4942_ -1
     x726 c_u_x5562_ -1
     x726 c_u_x5626_ -1
     x726 c_u_x5717_ -1
     x727 c_e_x4743_ -1
     x727 c_u_x4944_ -1
     x727 c_u_x5678_ -1
     x727 c_u_x5808_ -1
     x728 c_e_x4743_ -1
     x728 c_u_x4946_ -1
     x729 c_e_x4743_ -1
     x729 c_u_x4970_ -1
     x729 c_u_x5495_ -1
     x729 c_u_x5668_ -1
     x729 c_u_x5718_ -1
     x729 c_u_x5752_ -1
     x730 c_e_x4743_ -1
     x730 c_u_x4971_ -1
     x730 c_u_x5437_ -1
     x730 c_u_x5438_ -1
     x730 c_u_x5752_ -1
     x730 c_u_x5788_ -1
     x731 c_e_x4743_ -1
     x731 c_u_x4972_ -1
     x731 c_u_x5438_ -1
     x731 c_u_x5515_ -1
     x731 c_u_x5581_ -1
     x731 c_u_x5825_ -1
     x732 c_e_x4743_ -1
     x732 c_u_x4974_ -1
     x732 c_u_x5490_ -1
     x732 c_u_x5515_ -1
     x732 c_u_x5626_ -1
     x732 c_u_x5672_ -1
     x733 c_e_x4743_ -1
     x733 c_u_x4976_ -1
     x733 c_u_x5490_ -1
     x733 c_u_x5721_ -1
     x733 c_u_x5808_ -1
     x734 c_e_x4743_ -1
     x734 c_u_x4978_ -1
     x734 c_u_x5760_ -1
     x735 c_e_x4743_ -1
     x735 c_u_x5002_ -1
     x735 c_u_x5633_ -1
     x735 c_u_x5739_ -1
     x735 c_u_x5788_ -1
     x735 c_u_x5795_ -1
     x736 c_e_x4743_ -1
     x736 c_u_x5004_ -1
     x736 c_u_x5580_ -1
     x736 c_u_x5794_ -1
     x737 c_e_x4743_ -1
     x737 c_u_x5006_ -1
     x737 c_u_x5548_ -1
     x737 c_u_x5580_ -1
     x737 c_u_x5672_ -1
     x738 c_e_x4743_ -1
     x738 c_u_x5008_ -1
     x738 c_u_x5631_ -1
     x738 c_u_x5721_ -1
     x739 c_e_x4743_ -1
     x739 c_u_x5036_ -1
     x739 c_u_x5505_ -1
     x739 c_u_x5617_ -1
     x739 c_u_x5709_ -1
     x739 c_u_x5794_ -1
     x740 c_e_x4743_ -1
     x740 c_u_x5038_ -1
     x740 c_u_x5530_ -1
     x740 c_u_x5548_ -1
     x740 c_u_x5622_ -1
     x740 c_u_x5659_ -1
     x741 c_e_x4745_ -1
     x741 c_u_x4913_ -1
     x741 c_u_x5600_ -1
     x741 c_u_x5603_ -1
     x741 c_u_x5660_ -1
     x742 c_e_x4745_ -1
     x742 c_u_x4914_ -1
     x742 c_u_x5562_ -1
     x743 c_e_x4745_ -1
     x743 c_u_x4916_ -1
     x743 c_u_x5528_ -1
     x743 c_u_x5678_ -1
     x743 c_u_x5712_ -1
     x744 c_e_x4745_ -1
     x744 c_u_x4918_ -1
     x744 c_u_x5712_ -1
     x745 c_e_x4745_ -1
     x745 c_u_x4940_ -1
     x745 c_u_x5437_ -1
     x745 c_u_x5449_ -1
     x745 c_u_x5594_ -1
     x745 c_u_x5648_ -1
     x745 c_u_x5719_ -1
     x745 c_u_x5799_ -1
     x745 c_u_x5836_ -1
     x746 c_e_x4745_ -1
     x746 c_u_x4941_ -1
     x746 c_u_x5603_ -1
     x746 c_u_x5648_ -1
     x746 c_u_x5660_ -1
     x746 c_u_x5717_ -1
     x746 c_u_x5825_ -1
     x746 c_u_x5836_ -1
     x747 c_e_x4745_ -1
     x747 c_u_x4942_ -1
     x747 c_u_x5562_ -1
     x747 c_u_x5626_ -1
     x747 c_u_x5717_ -1
     x748 c_e_x4745_ -1
     x748 c_u_x4944_ -1
     x748 c_u_x5678_ -1
     x748 c_u_x5808_ -1
     x749 c_e_x4745_ -1
     x749 c_u_x4946_ -1
     x750 c_e_x4745_ -1
     x750 c_u_x4971_ -1
     x750 c_u_x5437_ -1
     x750 c_u_x5438_ -1
     x750 c_u_x5752_ -1
     x750 c_u_x5788_ -1
     x751 c_e_x4745_ -1
     x751 c_u_x4972_ -1
     x751 c_u_x5438_ -1
     x751 c_u_x5515_ -1
     x751 c_u_x5581_ -1
     x751 c_u_x5825_ -1
     x752 c_e_x4745_ -1
     x752 c_u_x4974_ -1
     x752 c_u_x5490_ -1
     x752 c_u_x5515_ -1
     x752 c_u_x5626_ -1
     x752 c_u_x5672_ -1
     x753 c_e_x4745_ -1
     x753 c_u_x4976_ -1
     x753 c_u_x5490_ -1
     x753 c_u_x5721_ -1
     x753 c_u_x5808_ -1
     x754 c_e_x4745_ -1
     x754 c_u_x4978_ -1
     x754 c_u_x5760_ -1
     x755 c_e_x4745_ -1
     x755 c_u_x4980_ -1
     x756 c_e_x4745_ -1
     x756 c_u_x5002_ -1
     x756 c_u_x5633_ -1
     x756 c_u_x5739_ -1
     x756 c_u_x5788_ -1
     x756 c_u_x5795_ -1
     x757 c_e_x4745_ -1
     x757 c_u_x5004_ -1
     x757 c_u_x5580_ -1
     x758 c_e_x4745_ -1
     x758 c_u_x5006_ -1
     x758 c_u_x5548_ -1
     x758 c_u_x5580_ -1
     x758 c_u_x5672_ -1
     x759 c_e_x4745_ -1
     x759 c_u_x5008_ -1
     x759 c_u_x5631_ -1
     x759 c_u_x5721_ -1
     x760 c_e_x4745_ -1
     x760 c_u_x5010_ -1
     x760 c_u_x5760_ -1
     x761 c_e_x4745_ -1
     x761 c_u_x5036_ -1
     x761 c_u_x5505_ -1
     x761 c_u_x5617_ -1
     x761 c_u_x5709_ -1
     x761 c_u_x5794_ -1
     x762 c_e_x4745_ -1
     x762 c_u_x5038_ -1
     x762 c_u_x5530_ -1
     x762 c_u_x5548_ -1
     x762 c_u_x5622_ -1
     x762 c_u_x5659_ -1
     x763 c_e_x4745_ -1
     x763 c_u_x5040_ -1
     x763 c_u_x5530_ -1
     x763 c_u_x5631_ -1
     x764 c_e_x4745_ -1
     x764 c_u_x5042_ -1
     x764 c_u_x5780_ -1
     x765 c_e_x4747_ -1
     x765 c_u_x4886_ -1
     x765 c_u_x5544_ -1
     x765 c_u_x5608_ -1
     x765 c_u_x5762_ -1
     x766 c_e_x4747_ -1
     x766 c_u_x4888_ -1
     x766 c_u_x5480_ -1
     x766 c_u_x5528_ -1
     x766 c_u_x5608_ -1
     x767 c_e_x4747_ -1
     x767 c_u_x4890_ -1
     x767 c_u_x5480_ -1
     x767 c_u_x5835_ -1
     x768 c_e_x4747_ -1
     x768 c_u_x4913_ -1
     x768 c_u_x5600_ -1
     x768 c_u_x5603_ -1
     x768 c_u_x5660_ -1
     x769 c_e_x4747_ -1
     x769 c_u_x4914_ -1
     x769 c_u_x5562_ -1
     x770 c_e_x4747_ -1
     x770 c_u_x4916_ -1
     x770 c_u_x5528_ -1
     x770 c_u_x5678_ -1
     x770 c_u_x5712_ -1
     x771 c_e_x4747_ -1
     x771 c_u_x4918_ -1
     x771 c_u_x5712_ -1
     x772 c_e_x4747_ -1
     x772 c_u_x4920_ -1
     x773 c_e_x4747_ -1
     x773 c_u_x4941_ -1
     x773 c_u_x5603_ -1
     x773 c_u_x5648_ -1
     x773 c_u_x5660_ -1
     x773 c_u_x5717_ -1
     x773 c_u_x5825_ -1
     x773 c_u_x5836_ -1
     x774 c_e_x4747_ -1
     x774 c_u_x4942_ -1
     x774 c_u_x5562_ -1
     x774 c_u_x5626_ -1
     x774 c_u_x5717_ -1
     x775 c_e_x4747_ -1
     x775 c_u_x4944_ -1
     x775 c_u_x5678_ -1
     x775 c_u_x5808_ -1
     x776 c_e_x4747_ -1
     x776 c_u_x4946_ -1
     x777 c_e_x4747_ -1
     x777 c_u_x4948_ -1
     x777 c_u_x5566_ -1
     x778 c_e_x4747_ -1
     x778 c_u_x4950_ -1
     x778 c_u_x5566_ -1
     x778 c_u_x5691_ -1
     x779 c_e_x4747_ -1
     x779 c_u_x4972_ -1
     x779 c_u_x5438_ -1
     x779 c_u_x5515_ -1
     x779 c_u_x5581_ -1
     x779 c_u_x5825_ -1
     x780 c_e_x4747_ -1
     x780 c_u_x4974_ -1
     x780 c_u_x5490_ -1
     x780 c_u_x5515_ -1
     x780 c_u_x5626_ -1
     x780 c_u_x5672_ -1
     x781 c_e_x4747_ -1
     x781 c_u_x4976_ -1
     x781 c_u_x5490_ -1
     x781 c_u_x5721_ -1
     x781 c_u_x5808_ -1
     x782 c_e_x4747_ -1
     x782 c_u_x4978_ -1
     x782 c_u_x5760_ -1
     x783 c_e_x4747_ -1
     x783 c_u_x4980_ -1
     x784 c_e_x4747_ -1
     x784 c_u_x4982_ -1
     x784 c_u_x5471_ -1
     x784 c_u_x5691_ -1
     x784 c_u_x5769_ -1
     x785 c_e_x4747_ -1
     x785 c_u_x5004_ -1
     x785 c_u_x5580_ -1
     x785 c_u_x5581_ -1
     x785 c_u_x5794_ -1
     x786 c_e_x4747_ -1
     x786 c_u_x5006_ -1
     x786 c_u_x5548_ -1
     x786 c_u_x5580_ -1
     x786 c_u_x5672_ -1
     x787 c_e_x4747_ -1
     x787 c_u_x5008_ -1
     x787 c_u_x5631_ -1
     x787 c_u_x5721_ -1
     x788 c_e_x4747_ -1
     x788 c_u_x5010_ -1
     x788 c_u_x5760_ -1
     x789 c_e_x4747_ -1
     x789 c_u_x5012_ -1
     x790 c_e_x4747_ -1
     x790 c_u_x5040_ -1
     x790 c_u_x5530_ -1
     x790 c_u_x5631_ -1
     x791 c_e_x4747_ -1
     x791 c_u_x5042_ -1
     x791 c_u_x5780_ -1
     x792 c_e_x4749_ -1
     x792 c_u_x4888_ -1
     x792 c_u_x5480_ -1
     x792 c_u_x5528_ -1
     x792 c_u_x5608_ -1
     x793 c_e_x4749_ -1
     x793 c_u_x4890_ -1
     x793 c_u_x5480_ -1
     x793 c_u_x5835_ -1
     x794 c_e_x4749_ -1
     x794 c_u_x4892_ -1
     x794 c_u_x5458_ -1
     x794 c_u_x5835_ -1
     x795 c_e_x4749_ -1
     x795 c_u_x4894_ -1
     x796 c_e_x4749_ -1
     x796 c_u_x4914_ -1
     x796 c_u_x5562_ -1
     x797 c_e_x4749_ -1
     x797 c_u_x4916_ -1
     x797 c_u_x5528_ -1
     x797 c_u_x5678_ -1
     x797 c_u_x5712_ -1
     x798 c_e_x4749_ -1
     x798 c_u_x4918_ -1
     x798 c_u_x5712_ -1
     x799 c_e_x4749_ -1
     x799 c_u_x4920_ -1
     x800 c_e_x4749_ -1
     x800 c_u_x4922_ -1
     x801 c_e_x4749_ -1
     x801 c_u_x4942_ -1
     x801 c_u_x5562_ -1
     x801 c_u_x5626_ -1
     x801 c_u_x5717_ -1
     x802 c_e_x4749_ -1
     x802 c_u_x4944_ -1
     x802 c_u_x5678_ -1
     x802 c_u_x5808_ -1
     x803 c_e_x4749_ -1
     x803 c_u_x4946_ -1
     x804 c_e_x4749_ -1
     x804 c_u_x4948_ -1
     x804 c_u_x5566_ -1
     x805 c_e_x4749_ -1
     x805 c_u_x4950_ -1
     x805 c_u_x5566_ -1
     x805 c_u_x5691_ -1
     x806 c_e_x4749_ -1
     x806 c_u_x4974_ -1
     x806 c_u_x5490_ -1
     x806 c_u_x5515_ -1
     x806 c_u_x5626_ -1
     x806 c_u_x5672_ -1
     x807 c_e_x4749_ -1
     x807 c_u_x4976_ -1
     x807 c_u_x5490_ -1
     x807 c_u_x5721_ -1
     x807 c_u_x5808_ -1
     x808 c_e_x4749_ -1
     x808 c_u_x4978_ -1
     x808 c_u_x5760_ -1
     x809 c_e_x4749_ -1
     x809 c_u_x4980_ -1
     x810 c_e_x4749_ -1
     x810 c_u_x4982_ -1
     x810 c_u_x5471_ -1
     x810 c_u_x5691_ -1
     x810 c_u_x5769_ -1
     x811 c_e_x4749_ -1
     x811 c_u_x5008_ -1
     x811 c_u_x5631_ -1
     x811 c_u_x5721_ -1
     x812 c_e_x4749_ -1
     x812 c_u_x5010_ -1
     x812 c_u_x5760_ -1
     x813 c_e_x4749_ -1
     x813 c_u_x5012_ -1
     x814 c_e_x4749_ -1
     x814 c_u_x5014_ -1
     x814 c_u_x5769_ -1
     x815 x4687 0.00056008495604438534
     x815 c_e_x4751_ -1
     x816 x4687 1.8423847238302142e-05
     x816 c_e_x4751_ -1
     x816 c_u_x5458_ -1
     x817 x4687 1.8423847238302142e-05
     x817 c_e_x4751_ -1
     x818 c_e_x4751_ -1
     x818 c_u_x4888_ -1
     x818 c_u_x5480_ -1
     x818 c_u_x5528_ -1
     x818 c_u_x5608_ -1
     x819 c_e_x4751_ -1
     x819 c_u_x4890_ -1
     x819 c_u_x5480_ -1
     x819 c_u_x5835_ -1
     x820 c_e_x4751_ -1
     x820 c_u_x4892_ -1
     x820 c_u_x5458_ -1
     x820 c_u_x5835_ -1
     x821 c_e_x4751_ -1
     x821 c_u_x4894_ -1
     x822 x4687 0.00056008495604438534
     x822 c_e_x4751_ -1
     x823 c_e_x4751_ -1
     x823 c_u_x4916_ -1
     x823 c_u_x5528_ -1
     x823 c_u_x5678_ -1
     x823 c_u_x5712_ -1
     x824 c_e_x4751_ -1
     x824 c_u_x4918_ -1
     x824 c_u_x5712_ -1
     x825 c_e_x4751_ -1
     x825 c_u_x4920_ -1
     x826 c_e_x4751_ -1
     x826 c_u_x4922_ -1
     x827 x4687 1.8423847238302142e-05
     x827 c_e_x4751_ -1
     x828 c_e_x4751_ -1
     x828 c_u_x4944_ -1
     x828 c_u_x5678_ -1
     x828 c_u_x5808_ -1
     x829 c_e_x4751_ -1
     x829 c_u_x4946_ -1
     x830 c_e_x4751_ -1
     x830 c_u_x4948_ -1
     x830 c_u_x5566_ -1
     x831 c_e_x4751_ -1
     x831 c_u_x4950_ -1
     x831 c_u_x5566_ -1
     x831 c_u_x5691_ -1
     x832 c_e_x4751_ -1
     x832 c_u_x4952_ -1
     x833 c_e_x4751_ -1
     x833 c_u_x4976_ -1
     x833 c_u_x5490_ -1
     x833 c_u_x5721_ -1
     x833 c_u_x5808_ -1
     x834 c_e_x4751_ -1
     x834 c_u_x4978_ -1
     x834 c_u_x5760_ -1
     x835 c_e_x4751_ -1
     x835 c_u_x4980_ -1
     x836 c_e_x4751_ -1
     x836 c_u_x4982_ -1
     x836 c_u_x5471_ -1
     x836 c_u_x5691_ -1
     x836 c_u_x5769_ -1
     x837 x4687 1.8423847238302142e-05
     x837 c_e_x4751_ -1
     x837 c_u_x5471_ -1
     x838 c_e_x4751_ -1
     x838 c_u_x5010_ -1
     x838 c_u_x5760_ -1
     x839 c_e_x4751_ -1
     x839 c_u_x5012_ -1
     x840 c_e_x4751_ -1
     x840 c_u_x5014_ -1
     x840 c_u_x5769_ -1
     x841 c_e_x4753_ -1
     x841 c_u_x4888_ -1
     x841 c_u_x5480_ -1
     x841 c_u_x5528_ -1
     x841 c_u_x5608_ -1
     x842 c_e_x4753_ -1
     x842 c_u_x4890_ -1
     x842 c_u_x5480_ -1
     x842 c_u_x5835_ -1
     x843 c_e_x4753_ -1
     x843 c_u_x4892_ -1
     x843 c_u_x5458_ -1
     x843 c_u_x5835_ -1
     x844 c_e_x4753_ -1
     x844 c_u_x4894_ -1
     x845 c_e_x4753_ -1
     x845 c_u_x4914_ -1
     x845 c_u_x5562_ -1
     x846 c_e_x4753_ -1
     x846 c_u_x4916_ -1
     x846 c_u_x5528_ -1
     x846 c_u_x5678_ -1
     x846 c_u_x5712_ -1
     x847 c_e_x4753_ -1
     x847 c_u_x4918_ -1
     x847 c_u_x5712_ -1
     x848 c_e_x4753_ -1
     x848 c_u_x4920_ -1
     x849 c_e_x4753_ -1
     x849 c_u_x4922_ -1
     x850 c_e_x4753_ -1
     x850 c_u_x4942_ -1
     x850 c_u_x5626_ -1
     x850 c_u_x5717_ -1
     x851 c_e_x4753_ -1
     x851 c_u_x4944_ -1
     x851 c_u_x5678_ -1
     x851 c_u_x5808_ -1
     x852 c_e_x4753_ -1
     x852 c_u_x4946_ -1
     x853 c_e_x4753_ -1
     x853 c_u_x4948_ -1
     x853 c_u_x5566_ -1
     x854 c_e_x4753_ -1
     x854 c_u_x4950_ -1
     x854 c_u_x5566_ -1
     x854 c_u_x5691_ -1
     x855 c_e_x4753_ -1
     x855 c_u_x4952_ -1
     x856 c_e_x4753_ -1
     x856 c_u_x4974_ -1
     x856 c_u_x5490_ -1
     x856 c_u_x5515_ -1
     x856 c_u_x5626_ -1
     x856 c_u_x5672_ -1
     x857 c_e_x4753_ -1
     x857 c_u_x4976_ -1
     x857 c_u_x5490_ -1
     x857 c_u_x5721_ -1
     x857 c_u_x5808_ -1
     x858 c_e_x4753_ -1
     x858 c_u_x4978_ -1
     x858 c_u_x5760_ -1
     x859 c_e_x4753_ -1
     x859 c_u_x4980_ -1
     x860 c_e_x4753_ -1
     x860 c_u_x4982_ -1
     x860 c_u_x5471_ -1
     x860 c_u_x5691_ -1
     x860 c_u_x5769_ -1
     x861 c_e_x4753_ -1
     x861 c_u_x5008_ -1
     x861 c_u_x5631_ -1
     x861 c_u_x5721_ -1
     x862 c_e_x4753_ -1
     x862 c_u_x5010_ -1
     x862 c_u_x5760_ -1
     x863 c_e_x4753_ -1
     x863 c_u_x5012_ -1
     x864 c_e_x4753_ -1
     x864 c_u_x5014_ -1
     x864 c_u_x5769_ -1
     x865 c_e_x4755_ -1
     x865 c_u_x4886_ -1
     x865 c_u_x5544_ -1
     x865 c_u_x5608_ -1
     x865 c_u_x5762_ -1
     x866 c_e_x4755_ -1
     x866 c_u_x4888_ -1
     x866 c_u_x5480_ -1
     x866 c_u_x5528_ -1
     x866 c_u_x5608_ -1
     x867 c_e_x4755_ -1
     x867 c_u_x4890_ -1
     x867 c_u_x5480_ -1
     x867 c_u_x5835_ -1
     x868 c_e_x4755_ -1
     x868 c_u_x4913_ -1
     x868 c_u_x5600_ -1
     x868 c_u_x5603_ -1
     x868 c_u_x5660_ -1
     x869 c_e_x4755_ -1
     x869 c_u_x4914_ -1
     x869 c_u_x5562_ -1
     x870 c_e_x4755_ -1
     x870 c_u_x4916_ -1
     x870 c_u_x5528_ -1
     x870 c_u_x5678_ -1
     x870 c_u_x5712_ -1
     x871 c_e_x4755_ -1
     x871 c_u_x4918_ -1
     x871 c_u_x5712_ -1
     x872 c_e_x4755_ -1
     x872 c_u_x4920_ -1
     x873 c_e_x4755_ -1
     x873 c_u_x4941_ -1
     x873 c_u_x5603_ -1
     x873 c_u_x5660_ -1
     x873 c_u_x5717_ -1
     x873 c_u_x5825_ -1
     x873 c_u_x5836_ -1
     x874 c_e_x4755_ -1
     x874 c_u_x4942_ -1
     x874 c_u_x5626_ -1
     x874 c_u_x5717_ -1
     x875 c_e_x4755_ -1
     x875 c_u_x4944_ -1
     x875 c_u_x5808_ -1
     x876 c_e_x4755_ -1
     x876 c_u_x4946_ -1
     x877 c_e_x4755_ -1
     x877 c_u_x4948_ -1
     x877 c_u_x5566_ -1
     x878 c_e_x4755_ -1
     x878 c_u_x4950_ -1
     x878 c_u_x5566_ -1
     x878 c_u_x5691_ -1
     x879 c_e_x4755_ -1
     x879 c_u_x4972_ -1
     x879 c_u_x5438_ -1
     x879 c_u_x5515_ -1
     x879 c_u_x5581_ -1
     x879 c_u_x5825_ -1
     x880 c_e_x4755_ -1
     x880 c_u_x4974_ -1
     x880 c_u_x5490_ -1
     x880 c_u_x5515_ -1
     x880 c_u_x5626_ -1
     x880 c_u_x5672_ -1
     x881 c_e_x4755_ -1
     x881 c_u_x4976_ -1
     x881 c_u_x5490_ -1
     x881 c_u_x5721_ -1
     x881 c_u_x5808_ -1
     x882 c_e_x4755_ -1
     x882 c_u_x4978_ -1
     x882 c_u_x5760_ -1
     x883 c_e_x4755_ -1
     x883 c_u_x4980_ -1
     x884 c_e_x4755_ -1
     x884 c_u_x4982_ -1
     x884 c_u_x5471_ -1
     x884 c_u_x5691_ -1
     x884 c_u_x5769_ -1
     x885 c_e_x4755_ -1
     x885 c_u_x5004_ -1
     x885 c_u_x5580_ -1
     x885 c_u_x5794_ -1
     x886 c_e_x4755_ -1
     x886 c_u_x5006_ -1
     x886 c_u_x5548_ -1
     x886 c_u_x5580_ -1
     x886 c_u_x5672_ -1
     x887 c_e_x4755_ -1
     x887 c_u_x5008_ -1
     x887 c_u_x5631_ -1
     x887 c_u_x5721_ -1
     x888 c_e_x4755_ -1
     x888 c_u_x5010_ -1
     x888 c_u_x5760_ -1
     x889 c_e_x4755_ -1
     x889 c_u_x5012_ -1
     x890 c_e_x4755_ -1
     x890 c_u_x5040_ -1
     x890 c_u_x5530_ -1
     x890 c_u_x5631_ -1
     x891 c_e_x4755_ -1
     x891 c_u_x5042_ -1
     x891 c_u_x5780_ -1
     x892 c_e_x4757_ -1
     x892 c_u_x4913_ -1
     x892 c_u_x5600_ -1
     x892 c_u_x5603_ -1
     x892 c_u_x5660_ -1
     x893 c_e_x4757_ -1
     x893 c_u_x4914_ -1
     x893 c_u_x5562_ -1
     x894 c_e_x4757_ -1
     x894 c_u_x4916_ -1
     x894 c_u_x5528_ -1
     x894 c_u_x5678_ -1
     x894 c_u_x5712_ -1
     x895 c_e_x4757_ -1
     x895 c_u_x4918_ -1
     x895 c_u_x5712_ -1
     x896 c_e_x4757_ -1
     x896 c_u_x4940_ -1
     x896 c_u_x5437_ -1
     x896 c_u_x5449_ -1
     x896 c_u_x5594_ -1
     x896 c_u_x5648_ -1
     x896 c_u_x5719_ -1
     x896 c_u_x5799_ -1
     x896 c_u_x5836_ -1
     x897 c_e_x4757_ -1
     x897 c_u_x4941_ -1
     x897 c_u_x5603_ -1
     x897 c_u_x5660_ -1
     x897 c_u_x5717_ -1
     x897 c_u_x5825_ -1
     x897 c_u_x5836_ -1
     x898 c_e_x4757_ -1
     x898 c_u_x4942_ -1
     x898 c_u_x5626_ -1
     x898 c_u_x5717_ -1
     x899 c_e_x4757_ -1
     x899 c_u_x4944_ -1
     x899 c_u_x5808_ -1
     x900 c_e_x4757_ -1
     x900 c_u_x4946_ -1
     x901 c_e_x4757_ -1
     x901 c_u_x4948_ -1
     x901 c_u_x5566_ -1
     x902 c_e_x4757_ -1
     x902 c_u_x4971_ -1
     x902 c_u_x5437_ -1
     x902 c_u_x5438_ -1
     x902 c_u_x5752_ -1
     x902 c_u_x5788_ -1
     x903 c_e_x4757_ -1
     x903 c_u_x4972_ -1
     x903 c_u_x5438_ -1
     x903 c_u_x5515_ -1
     x903 c_u_x5581_ -1
     x903 c_u_x5825_ -1
     x904 c_e_x4757_ -1
     x904 c_u_x4974_ -1
     x904 c_u_x5490_ -1
     x904 c_u_x5515_ -1
     x904 c_u_x5626_ -1
     x904 c_u_x5672_ -1
     x905 c_e_x4757_ -1
     x905 c_u_x4976_ -1
     x905 c_u_x5490_ -1
     x905 c_u_x5721_ -1
     x905 c_u_x5808_ -1
     x906 c_e_x4757_ -1
     x906 c_u_x4978_ -1
     x906 c_u_x5760_ -1
     x907 c_e_x4757_ -1
     x907 c_u_x4980_ -1
     x908 c_e_x4757_ -1
     x908 c_u_x5002_ -1
     x908 c_u_x5633_ -1
     x908 c_u_x5739_ -1
     x908 c_u_x5788_ -1
     x908 c_u_x5795_ -1
     x909 c_e_x4757_ -1
     x909 c_u_x5004_ -1
     x909 c_u_x5580_ -1
     x909 c_u_x5794_ -1
     x910 c_e_x4757_ -1
     x910 c_u_x5006_ -1
     x910 c_u_x5548_ -1
     x910 c_u_x5580_ -1
     x910 c_u_x5672_ -1
     x911 c_e_x4757_ -1
     x911 c_u_x5008_ -1
     x911 c_u_x5631_ -1
     x911 c_u_x5721_ -1
     x912 c_e_x4757_ -1
     x912 c_u_x5010_ -1
     x912 c_u_x5760_ -1
     x913 c_e_x4757_ -1
     x913 c_u_x5036_ -1
     x913 c_u_x5505_ -1
     x913 c_u_x5617_ -1
     x913 c_u_x5709_ -1
     x913 c_u_x5794_ -1
     x914 c_e_x4757_ -1
     x914 c_u_x5038_ -1
     x914 c_u_x5530_ -1
     x914 c_u_x5548_ -1
     x914 c_u_x5622_ -1
     x914 c_u_x5659_ -1
     x915 c_e_x4757_ -1
     x915 c_u_x5040_ -1
     x915 c_u_x5530_ -1
     x915 c_u_x5631_ -1
     x916 c_e_x4757_ -1
     x916 c_u_x5042_ -1
     x916 c_u_x5780_ -1
     x917 c_e_x4759_ -1
     x917 c_u_x4913_ -1
     x917 c_u_x5600_ -1
     x917 c_u_x5603_ -1
     x917 c_u_x5660_ -1
     x918 c_e_x4759_ -1
     x918 c_u_x4914_ -1
     x918 c_u_x5562_ -1
     x919 c_e_x4759_ -1
     x919 c_u_x4916_ -1
     x919 c_u_x5528_ -1
     x919 c_u_x5678_ -1
     x919 c_u_x5712_ -1
     x920 c_e_x4759_ -1
     x920 c_u_x4918_ -1
     x920 c_u_x5712_ -1
     x921 c_e_x4759_ -1
     x921 c_u_x4940_ -1
     x921 c_u_x5437_ -1
     x921 c_u_x5449_ -1
     x921 c_u_x5594_ -1
     x921 c_u_x5648_ -1
     x921 c_u_x5719_ -1
     x921 c_u_x5799_ -1
     x921 c_u_x5836_ -1
     x922 c_e_x4759_ -1
     x922 c_u_x4941_ -1
     x922 c_u_x5603_ -1
     x922 c_u_x5648_ -1
     x922 c_u_x5660_ -1
     x922 c_u_x5717_ -1
     x922 c_u_x5825_ -1
     x922 c_u_x5836_ -1
     x923 c_e_x4759_ -1
     x923 c_u_x4942_ -1
     x923 c_u_x5562_ -1
     x923 c_u_x5626_ -1
     x923 c_u_x5717_ -1
     x924 c_e_x4759_ -1
     x924 c_u_x4944_ -1
     x924 c_u_x5678_ -1
     x924 c_u_x5808_ -1
     x925 c_e_x4759_ -1
     x925 c_u_x4946_ -1
     x926 c_e_x4759_ -1
     x926 c_u_x4971_ -1
     x926 c_u_x5437_ -1
     x926 c_u_x5438_ -1
     x926 c_u_x5752_ -1
     x926 c_u_x5788_ -1
     x927 c_e_x4759_ -1
     x927 c_u_x4972_ -1
     x927 c_u_x5438_ -1
     x927 c_u_x5515_ -1
     x927 c_u_x5581_ -1
     x927 c_u_x5825_ -1
     x928 c_e_x4759_ -1
     x928 c_u_x4974_ -1
     x928 c_u_x5490_ -1
     x928 c_u_x5515_ -1
     x928 c_u_x5626_ -1
     x928 c_u_x5672_ -1
     x929 c_e_x4759_ -1
     x929 c_u_x4976_ -1
     x929 c_u_x5490_ -1
     x929 c_u_x5721_ -1
     x929 c_u_x5808_ -1
     x930 c_e_x4759_ -1
     x930 c_u_x4978_ -1
     x930 c_u_x5760_ -1
     x931 c_e_x4759_ -1
     x931 c_u_x4980_ -1
     x932 c_e_x4759_ -1
     x932 c_u_x5002_ -1
     x932 c_u_x5633_ -1
     x932 c_u_x5739_ -1
     x932 c_u_x5788_ -1
     x932 c_u_x5795_ -1
     x933 c_e_x4759_ -1
     x933 c_u_x5004_ -1
     x933 c_u_x5580_ -1
     x934 c_e_x4759_ -1
     x934 c_u_x5006_ -1
     x934 c_u_x5548_ -1
     x934 c_u_x5580_ -1
     x934 c_u_x5672_ -1
     x935 c_e_x4759_ -1
     x935 c_u_x5008_ -1
     x935 c_u_x5631_ -1
     x935 c_u_x5721_ -1
     x936 c_e_x4759_ -1
     x936 c_u_x5010_ -1
     x936 c_u_x5760_ -1
     x937 c_e_x4759_ -1
     x937 c_u_x5036_ -1
     x937 c_u_x5505_ -1
     x937 c_u_x5617_ -1
     x937 c_u_x5709_ -1
     x937 c_u_x5794_ -1
     x938 c_e_x4759_ -1
     x938 c_u_x5038_ -1
     x938 c_u_x5530_ -1
     x938 c_u_x5548_ -1
     x938 c_u_x5622_ -1
     x938 c_u_x5659_ -1
     x939 c_e_x4759_ -1
     x939 c_u_x5040_ -1
     x939 c_u_x5530_ -1
     x939 c_u_x5631_ -1
     x940 c_e_x4759_ -1
     x940 c_u_x5042_ -1
     x940 c_u_x5780_ -1
     x941 c_e_x4761_ -1
     x941 c_u_x4941_ -1
     x941 c_u_x5603_ -1
     x941 c_u_x5648_ -1
     x941 c_u_x5660_ -1
     x941 c_u_x5717_ -1
     x941 c_u_x5825_ -1
     x941 c_u_x5836_ -1
     x942 c_e_x4761_ -1
     x942 c_u_x4942_ -1
     x942 c_u_x5562_ -1
     x942 c_u_x5626_ -1
     x942 c_u_x5717_ -1
     x943 c_e_x4761_ -1
     x943 c_u_x4944_ -1
     x943 c_u_x5678_ -1
     x943 c_u_x5808_ -1
     x944 c_e_x4761_ -1
     x944 c_u_x4946_ -1
     x945 c_e_x4761_ -1
     x945 c_u_x4971_ -1
     x945 c_u_x5437_ -1
     x945 c_u_x5438_ -1
     x945 c_u_x5752_ -1
     x945 c_u_x5788_ -1
     x946 c_e_x4761_ -1
     x946 c_u_x4972_ -1
     x946 c_u_x5438_ -1
     x946 c_u_x5515_ -1
     x946 c_u_x5581_ -1
     x946 c_u_x5825_ -1
     x947 c_e_x4761_ -1
     x947 c_u_x4974_ -1
     x947 c_u_x5490_ -1
     x947 c_u_x5515_ -1
     x947 c_u_x5626_ -1
     x947 c_u_x5672_ -1
     x948 c_e_x4761_ -1
     x948 c_u_x4976_ -1
     x948 c_u_x5490_ -1
     x948 c_u_x5721_ -1
     x948 c_u_x5808_ -1
     x949 c_e_x4761_ -1
     x949 c_u_x4978_ -1
     x949 c_u_x5760_ -1
     x950 c_e_x4761_ -1
     x950 c_u_x5002_ -1
     x950 c_u_x5633_ -1
     x950 c_u_x5739_ -1
     x950 c_u_x5788_ -1
     x950 c_u_x5795_ -1
     x951 c_e_x4761_ -1
     x951 c_u_x5004_ -1
     x951 c_u_x5580_ -1
     x951 c_u_x5581_ -1
     x951 c_u_x5794_ -1
     x952 c_e_x4761_ -1
     x952 c_u_x5006_ -1
     x952 c_u_x5548_ -1
     x952 c_u_x5580_ -1
     x952 c_u_x5672_ -1
     x953 c_e_x4761_ -1
     x953 c_u_x5008_ -1
     x953 c_u_x5631_ -1
     x953 c_u_x5721_ -1
     x954 c_e_x4761_ -1
     x954 c_u_x5010_ -1
     x954 c_u_x5760_ -1
     x955 c_e_x4761_ -1
     x955 c_u_x5012_ -1
     x956 c_e_x4761_ -1
     x956 c_u_x5034_ -1
     x956 c_u_x5440_ -1
     x956 c_u_x5505_ -1
     x956 c_u_x5633_ -1
     x956 c_u_x5676_ -1
     x956 c_u_x5709_ -1
     x956 c_u_x5747_ -1
     x957 c_e_x4761_ -1
     x957 c_u_x5036_ -1
     x957 c_u_x5505_ -1
     x957 c_u_x5617_ -1
     x957 c_u_x5709_ -1
     x957 c_u_x5794_ -1
     x958 c_e_x4761_ -1
     x958 c_u_x5038_ -1
     x958 c_u_x5530_ -1
     x958 c_u_x5548_ -1
     x958 c_u_x5622_ -1
     x958 c_u_x5659_ -1
     x959 c_e_x4761_ -1
     x959 c_u_x5040_ -1
     x959 c_u_x5530_ -1
     x959 c_u_x5631_ -1
     x960 c_e_x4761_ -1
     x960 c_u_x5042_ -1
     x960 c_u_x5780_ -1
     x961 c_e_x4761_ -1
     x961 c_u_x5062_ -1
     x961 c_u_x5540_ -1
     x961 c_u_x5617_ -1
     x962 c_e_x4761_ -1
     x962 c_u_x5064_ -1
     x962 c_u_x5557_ -1
     x962 c_u_x5622_ -1
     x963 c_e_x4761_ -1
     x963 c_u_x5066_ -1
     x963 c_u_x5557_ -1
     x963 c_u_x5751_ -1
     x963 c_u_x5771_ -1
     x963 c_u_x5817_ -1
     x964 c_e_x4761_ -1
     x964 c_u_x5068_ -1
     x965 c_e_x4763_ -1
     x965 c_u_x4972_ -1
     x965 c_u_x5438_ -1
     x965 c_u_x5515_ -1
     x965 c_u_x5581_ -1
     x965 c_u_x5825_ -1
     x966 c_e_x4763_ -1
     x966 c_u_x4974_ -1
     x966 c_u_x5490_ -1
     x966 c_u_x5515_ -1
     x966 c_u_x5626_ -1
     x966 c_u_x5672_ -1
     x967 c_e_x4763_ -1
     x967 c_u_x4976_ -1
     x967 c_u_x5490_ -1
     x967 c_u_x5721_ -1
     x967 c_u_x5808_ -1
     x968 c_e_x4763_ -1
     x968 c_u_x4978_ -1
     x968 c_u_x5760_ -1
     x969 c_e_x4763_ -1
     x969 c_u_x5002_ -1
     x969 c_u_x5633_ -1
     x969 c_u_x5739_ -1
     x969 c_u_x5788_ -1
     x969 c_u_x5795_ -1
     x970 c_e_x4763_ -1
     x970 c_u_x5004_ -1
     x970 c_u_x5580_ -1
     x970 c_u_x5581_ -1
     x970 c_u_x5794_ -1
     x971 c_e_x4763_ -1
     x971 c_u_x5006_ -1
     x971 c_u_x5548_ -1
     x971 c_u_x5580_ -1
     x971 c_u_x5672_ -1
     x972 c_e_x4763_ -1
     x972 c_u_x5008_ -1
     x972 c_u_x5631_ -1
     x972 c_u_x5721_ -1
     x973 c_e_x4763_ -1
     x973 c_u_x5010_ -1
     x973 c_u_x5760_ -1
     x974 c_e_x4763_ -1
     x974 c_u_x5034_ -1
     x974 c_u_x5440_ -1
     x974 c_u_x5505_ -1
     x974 c_u_x5633_ -1
     x974 c_u_x5676_ -1
     x974 c_u_x5747_ -1
     x975 c_e_x4763_ -1
     x975 c_u_x5036_ -1
     x975 c_u_x5505_ -1
     x975 c_u_x5617_ -1
     x975 c_u_x5709_ -1
     x975 c_u_x5794_ -1
     x976 c_e_x4763_ -1
     x976 c_u_x5038_ -1
     x976 c_u_x5530_ -1
     x976 c_u_x5548_ -1
     x976 c_u_x5622_ -1
     x976 c_u_x5659_ -1
     x977 c_e_x4763_ -1
     x977 c_u_x5040_ -1
     x977 c_u_x5530_ -1
     x977 c_u_x5631_ -1
     x978 c_e_x4763_ -1
     x978 c_u_x5042_ -1
     x978 c_u_x5780_ -1
     x979 c_e_x4763_ -1
     x979 c_u_x5044_ -1
     x979 c_u_x5780_ -1
     x980 c_e_x4763_ -1
     x980 c_u_x5060_ -1
     x980 c_u_x5440_ -1
     x980 c_u_x5625_ -1
     x980 c_u_x5747_ -1
     x980 c_u_x5756_ -1
     x981 c_e_x4763_ -1
     x981 c_u_x5062_ -1
     x981 c_u_x5540_ -1
     x981 c_u_x5617_ -1
     x982 c_e_x4763_ -1
     x982 c_u_x5064_ -1
     x982 c_u_x5557_ -1
     x982 c_u_x5622_ -1
     x983 c_e_x4763_ -1
     x983 c_u_x5066_ -1
     x983 c_u_x5557_ -1
     x983 c_u_x5751_ -1
     x983 c_u_x5771_ -1
     x983 c_u_x5817_ -1
     x984 c_e_x4763_ -1
     x984 c_u_x5068_ -1
     x985 c_e_x4763_ -1
     x985 c_u_x5092_ -1
     x985 c_u_x5540_ -1
     x985 c_u_x5637_ -1
     x985 c_u_x5778_ -1
     x986 c_e_x4763_ -1
     x986 c_u_x5094_ -1
     x986 c_u_x5524_ -1
     x986 c_u_x5778_ -1
     x987 c_e_x4763_ -1
     x987 c_u_x5096_ -1
     x987 c_u_x5524_ -1
     x987 c_u_x5526_ -1
     x987 c_u_x5751_ -1
     x987 c_u_x5771_ -1
     x987 c_u_x5817_ -1
     x988 c_e_x4763_ -1
     x988 c_u_x5098_ -1
     x989 c_e_x4765_ -1
     x989 c_u_x5004_ -1
     x989 c_u_x5580_ -1
     x989 c_u_x5581_ -1
     x989 c_u_x5794_ -1
     x990 c_e_x4765_ -1
     x990 c_u_x5006_ -1
     x990 c_u_x5548_ -1
     x990 c_u_x5580_ -1
     x990 c_u_x5672_ -1
     x991 c_e_x4765_ -1
     x991 c_u_x5008_ -1
     x991 c_u_x5631_ -1
     x991 c_u_x5721_ -1
     x992 c_e_x4765_ -1
     x992 c_u_x5034_ -1
     x992 c_u_x5440_ -1
     x992 c_u_x5505_ -1
     x992 c_u_x5633_ -1
     x992 c_u_x5676_ -1
     x992 c_u_x5709_ -1
     x992 c_u_x5739_ -1
     x992 c_u_x5747_ -1
     x993 c_e_x4765_ -1
     x993 c_u_x5036_ -1
     x993 c_u_x5505_ -1
     x993 c_u_x5617_ -1
     x993 c_u_x5709_ -1
     x993 c_u_x5794_ -1
     x994 c_e_x4765_ -1
     x994 c_u_x5038_ -1
     x994 c_u_x5530_ -1
     x994 c_u_x5548_ -1
     x994 c_u_x5622_ -1
     x994 c_u_x5659_ -1
     x995 c_e_x4765_ -1
     x995 c_u_x5040_ -1
     x995 c_u_x5530_ -1
     x995 c_u_x5631_ -1
     x996 c_e_x4765_ -1
     x996 c_u_x5042_ -1
     x996 c_u_x5780_ -1
     x997 c_e_x4765_ -1
     x997 c_u_x5060_ -1
     x997 c_u_x5440_ -1
     x997 c_u_x5625_ -1
     x997 c_u_x5747_ -1
     x997 c_u_x5756_ -1
     x998 c_e_x4765_ -1
     x998 c_u_x5062_ -1
     x998 c_u_x5540_ -1
     x998 c_u_x5617_ -1
     x999 c_e_x4765_ -1
     x999 c_u_x5064_ -1
     x999 c_u_x5557_ -1
     x999 c_u_x5622_ -1
     x1000 c_e_x4765_ -1
     x1000 c_u_x5066_ -1
     x1000 c_u_x5557_ -1
     x1000 c_u_x5751_ -1
     x1000 c_u_x5771_ -1
     x1000 c_u_x5817_ -1
     x1001 c_e_x4765_ -1
     x1001 c_u_x5068_ -1
     x1002 c_e_x4765_ -1
     x1002 c_u_x5070_ -1
     x1002 c_u_x5674_ -1
     x1003 c_e_x4765_ -1
     x1003 c_u_x5090_ -1
     x1003 c_u_x5625_ -1
     x1003 c_u_x5637_ -1
     x1004 c_e_x4765_ -1
     x1004 c_u_x5092_ -1
     x1004 c_u_x5540_ -1
     x1004 c_u_x5637_ -1
     x1004 c_u_x5778_ -1
     x1005 c_e_x4765_ -1
     x1005 c_u_x5094_ -1
     x1005 c_u_x5524_ -1
     x1005 c_u_x5778_ -1
     x1006 c_e_x4765_ -1
     x1006 c_u_x5096_ -1
     x1006 c_u_x5524_ -1
     x1006 c_u_x5526_ -1
     x1006 c_u_x5751_ -1
     x1006 c_u_x5771_ -1
     x1006 c_u_x5817_ -1
     x1007 c_e_x4765_ -1
     x1007 c_u_x5098_ -1
     x1008 c_e_x4765_ -1
     x1008 c_u_x5124_ -1
     x1008 c_u_x5538_ -1
     x1009 c_e_x4765_ -1
     x1009 c_u_x5126_ -1
     x1009 c_u_x5645_ -1
     x1009 c_u_x5670_ -1
     x1009 c_u_x5738_ -1
     x1010 c_e_x4765_ -1
     x1010 c_u_x5128_ -1
     x1010 c_u_x5645_ -1
     x1010 c_u_x5738_ -1
     x1011 c_e_x4765_ -1
     x1011 c_u_x5130_ -1
     x1012 c_e_x4765_ -1
     x1012 c_u_x5162_ -1
     x1012 c_u_x5670_ -1
     x1013 c_e_x4767_ -1
     x1013 c_u_x5034_ -1
     x1013 c_u_x5440_ -1
     x1013 c_u_x5505_ -1
     x1013 c_u_x5633_ -1
     x1013 c_u_x5676_ -1
     x1013 c_u_x5709_ -1
     x1013 c_u_x5747_ -1
     x1014 c_e_x4767_ -1
     x1014 c_u_x5036_ -1
     x1014 c_u_x5505_ -1
     x1014 c_u_x5617_ -1
     x1014 c_u_x5709_ -1
     x1014 c_u_x5794_ -1
     x1015 c_e_x4767_ -1
     x1015 c_u_x5038_ -1
     x1015 c_u_x5530_ -1
     x1015 c_u_x5548_ -1
     x1015 c_u_x5622_ -1
     x1015 c_u_x5659_ -1
     x1016 c_e_x4767_ -1
     x1016 c_u_x5040_ -1
     x1016 c_u_x5530_ -1
     x1016 c_u_x5631_ -1
     x1017 c_e_x4767_ -1
     x1017 c_u_x5058_ -1
     x1017 c_u_x5517_ -1
     x1017 c_u_x5575_ -1
     x1017 c_u_x5756_ -1
     x1018 c_e_x4767_ -1
     x1018 c_u_x5060_ -1
     x1018 c_u_x5440_ -1
     x1018 c_u_x5625_ -1
     x1018 c_u_x5756_ -1
     x1019 c_e_x4767_ -1
     x1019 c_u_x5062_ -1
     x1019 c_u_x5540_ -1
     x1019 c_u_x5617_ -1
     x1020 c_e_x4767_ -1
     x1020 c_u_x5064_ -1
     x1020 c_u_x5557_ -1
     x1020 c_u_x5622_ -1
     x1021 c_e_x4767_ -1
     x1021 c_u_x5066_ -1
     x1021 c_u_x5557_ -1
     x1021 c_u_x5751_ -1
     x1021 c_u_x5771_ -1
     x1021 c_u_x5817_ -1
     x1022 c_e_x4767_ -1
     x1022 c_u_x5068_ -1
     x1023 c_e_x4767_ -1
     x1023 c_u_x5088_ -1
     x1023 c_u_x5519_ -1
     x1024 c_e_x4767_ -1
     x1024 c_u_x5090_ -1
     x1024 c_u_x5625_ -1
     x1024 c_u_x5637_ -1
     x1025 c_e_x4767_ -1
     x1025 c_u_x5092_ -1
     x1025 c_u_x5540_ -1
     x1025 c_u_x5637_ -1
     x1025 c_u_x5778_ -1
     x1026 c_e_x4767_ -1
     x1026 c_u_x5094_ -1
     x1026 c_u_x5524_ -1
     x1026 c_u_x5778_ -1
     x1027 c_e_x4767_ -1
     x1027 c_u_x5096_ -1
     x1027 c_u_x5524_ -1
     x1027 c_u_x5526_ -1
     x1027 c_u_x5751_ -1
     x1027 c_u_x5771_ -1
     x1027 c_u_x5817_ -1
     x1028 c_e_x4767_ -1
     x1028 c_u_x5098_ -1
     x1029 c_e_x4767_ -1
     x1029 c_u_x5120_ -1
     x1029 c_u_x5507_ -1
     x1030 c_e_x4767_ -1
     x1030 c_u_x5122_ -1
     x1030 c_u_x5538_ -1
     x1031 c_e_x4767_ -1
     x1031 c_u_x5124_ -1
     x1031 c_u_x5538_ -1
     x1032 c_e_x4767_ -1
     x1032 c_u_x5126_ -1
     x1032 c_u_x5645_ -1
     x1032 c_u_x5670_ -1
     x1032 c_u_x5738_ -1
     x1033 c_e_x4767_ -1
     x1033 c_u_x5128_ -1
     x1033 c_u_x5526_ -1
     x1033 c_u_x5645_ -1
     x1033 c_u_x5738_ -1
     x1034 c_e_x4767_ -1
     x1034 c_u_x5158_ -1
     x1034 c_u_x5555_ -1
     x1035 c_e_x4767_ -1
     x1035 c_u_x5160_ -1
     x1035 c_u_x5822_ -1
     x1036 c_e_x4767_ -1
     x1036 c_u_x5162_ -1
     x1036 c_u_x5670_ -1
     x1037 c_e_x4767_ -1
     x1037 c_u_x5164_ -1
     x1038 c_e_x4769_ -1
     x1038 c_u_x5032_ -1
     x1038 c_u_x5517_ -1
     x1038 c_u_x5522_ -1
     x1038 c_u_x5676_ -1
     x1038 c_u_x5754_ -1
     x1039 c_e_x4769_ -1
     x1039 c_u_x5034_ -1
     x1039 c_u_x5440_ -1
     x1039 c_u_x5505_ -1
     x1039 c_u_x5633_ -1
     x1039 c_u_x5676_ -1
     x1039 c_u_x5709_ -1
     x1039 c_u_x5739_ -1
     x1039 c_u_x5747_ -1
     x1040 c_e_x4769_ -1
     x1040 c_u_x5036_ -1
     x1040 c_u_x5505_ -1
     x1040 c_u_x5617_ -1
     x1040 c_u_x5659_ -1
     x1040 c_u_x5709_ -1
     x1040 c_u_x5794_ -1
     x1041 c_e_x4769_ -1
     x1041 c_u_x5038_ -1
     x1041 c_u_x5530_ -1
     x1041 c_u_x5548_ -1
     x1041 c_u_x5622_ -1
     x1041 c_u_x5659_ -1
     x1042 c_e_x4769_ -1
     x1042 c_u_x5058_ -1
     x1042 c_u_x5517_ -1
     x1042 c_u_x5575_ -1
     x1042 c_u_x5756_ -1
     x1043 c_e_x4769_ -1
     x1043 c_u_x5060_ -1
     x1043 c_u_x5440_ -1
     x1043 c_u_x5625_ -1
     x1043 c_u_x5756_ -1
     x1044 c_e_x4769_ -1
     x1044 c_u_x5062_ -1
     x1044 c_u_x5540_ -1
     x1044 c_u_x5617_ -1
     x1045 c_e_x4769_ -1
     x1045 c_u_x5064_ -1
     x1045 c_u_x5557_ -1
     x1045 c_u_x5622_ -1
     x1046 c_e_x4769_ -1
     x1046 c_u_x5086_ -1
     x1046 c_u_x5519_ -1
     x1046 c_u_x5707_ -1
     x1047 c_e_x4769_ -1
     x1047 c_u_x5088_ -1
     x1047 c_u_x5519_ -1
     x1048 c_e_x4769_ -1
     x1048 c_u_x5090_ -1
     x1048 c_u_x5625_ -1
     x1048 c_u_x5637_ -1
     x1049 c_e_x4769_ -1
     x1049 c_u_x5092_ -1
     x1049 c_u_x5540_ -1
     x1049 c_u_x5637_ -1
     x1049 c_u_x5778_ -1
     x1050 c_e_x4769_ -1
     x1050 c_u_x5094_ -1
     x1050 c_u_x5524_ -1
     x1050 c_u_x5778_ -1
     x1051 c_e_x4769_ -1
     x1051 c_u_x5096_ -1
     x1051 c_u_x5524_ -1
     x1051 c_u_x5526_ -1
     x1051 c_u_x5751_ -1
     x1051 c_u_x5771_ -1
     x1051 c_u_x5817_ -1
     x1052 c_e_x4769_ -1
     x1052 c_u_x5118_ -1
     x1052 c_u_x5507_ -1
     x1052 c_u_x5607_ -1
     x1053 c_e_x4769_ -1
     x1053 c_u_x5120_ -1
     x1053 c_u_x5507_ -1
     x1054 c_e_x4769_ -1
     x1054 c_u_x5122_ -1
     x1054 c_u_x5538_ -1
     x1055 c_e_x4769_ -1
     x1055 c_u_x5124_ -1
     x1055 c_u_x5538_ -1
     x1056 c_e_x4769_ -1
     x1056 c_u_x5126_ -1
     x1056 c_u_x5645_ -1
     x1056 c_u_x5670_ -1
     x1056 c_u_x5738_ -1
     x1057 c_e_x4769_ -1
     x1057 c_u_x5128_ -1
     x1057 c_u_x5645_ -1
     x1057 c_u_x5738_ -1
     x1058 c_e_x4769_ -1
     x1058 c_u_x5156_ -1
     x1058 c_u_x5536_ -1
     x1058 c_u_x5555_ -1
     x1059 c_e_x4769_ -1
     x1059 c_u_x5158_ -1
     x1059 c_u_x5555_ -1
     x1060 c_e_x4769_ -1
     x1060 c_u_x5160_ -1
     x1060 c_u_x5822_ -1
     x1061 c_e_x4769_ -1
     x1061 c_u_x5162_ -1
     x1061 c_u_x5670_ -1
     x1062 c_e_x4769_ -1
     x1062 c_u_x5190_ -1
     x1062 c_u_x5514_ -1
     x1063 c_e_x4769_ -1
     x1063 c_u_x5192_ -1
     x1063 c_u_x5822_ -1
     x1064 c_e_x4771_ -1
     x1064 c_u_x5056_ -1
     x1064 c_u_x5575_ -1
     x1064 c_u_x5641_ -1
     x1064 c_u_x5792_ -1
     x1065 c_e_x4771_ -1
     x1065 c_u_x5058_ -1
     x1065 c_u_x5517_ -1
     x1065 c_u_x5575_ -1
     x1065 c_u_x5756_ -1
     x1066 c_e_x4771_ -1
     x1066 c_u_x5060_ -1
     x1066 c_u_x5440_ -1
     x1066 c_u_x5625_ -1
     x1066 c_u_x5756_ -1
     x1067 c_e_x4771_ -1
     x1067 c_u_x5062_ -1
     x1067 c_u_x5540_ -1
     x1067 c_u_x5617_ -1
     x1068 c_e_x4771_ -1
     x1068 c_u_x5084_ -1
     x1068 c_u_x5532_ -1
     x1068 c_u_x5707_ -1
     x1068 c_u_x5758_ -1
     x1069 c_e_x4771_ -1
     x1069 c_u_x5086_ -1
     x1069 c_u_x5519_ -1
     x1069 c_u_x5707_ -1
     x1070 c_e_x4771_ -1
     x1070 c_u_x5088_ -1
     x1070 c_u_x5519_ -1
     x1071 c_e_x4771_ -1
     x1071 c_u_x5090_ -1
     x1071 c_u_x5625_ -1
     x1071 c_u_x5637_ -1
     x1072 c_e_x4771_ -1
     x1072 c_u_x5092_ -1
     x1072 c_u_x5540_ -1
     x1072 c_u_x5637_ -1
     x1072 c_u_x5778_ -1
     x1073 c_e_x4771_ -1
     x1073 c_u_x5094_ -1
     x1073 c_u_x5524_ -1
     x1073 c_u_x5778_ -1
     x1074 c_e_x4771_ -1
     x1074 c_u_x5116_ -1
     x1074 c_u_x5494_ -1
     x1074 c_u_x5532_ -1
     x1075 c_e_x4771_ -1
     x1075 c_u_x5118_ -1
     x1075 c_u_x5507_ -1
     x1075 c_u_x5607_ -1
     x1076 c_e_x4771_ -1
     x1076 c_u_x5120_ -1
     x1076 c_u_x5507_ -1
     x1077 c_e_x4771_ -1
     x1077 c_u_x5122_ -1
     x1077 c_u_x5538_ -1
     x1078 c_e_x4771_ -1
     x1078 c_u_x5124_ -1
     x1078 c_u_x5538_ -1
     x1079 c_e_x4771_ -1
     x1079 c_u_x5126_ -1
     x1079 c_u_x5645_ -1
     x1079 c_u_x5670_ -1
     x1079 c_u_x5738_ -1
     x1080 c_e_x4771_ -1
     x1080 c_u_x5154_ -1
     x1080 c_u_x5536_ -1
     x1080 c_u_x5607_ -1
     x1081 c_e_x4771_ -1
     x1081 c_u_x5156_ -1
     x1081 c_u_x5536_ -1
     x1081 c_u_x5555_ -1
     x1082 c_e_x4771_ -1
     x1082 c_u_x5158_ -1
     x1082 c_u_x5555_ -1
     x1083 c_e_x4771_ -1
     x1083 c_u_x5160_ -1
     x1083 c_u_x5822_ -1
     x1084 c_e_x4771_ -1
     x1084 c_u_x5162_ -1
     x1084 c_u_x5670_ -1
     x1085 c_e_x4771_ -1
     x1085 c_u_x5186_ -1
     x1085 c_u_x5460_ -1
     x1086 c_e_x4771_ -1
     x1086 c_u_x5188_ -1
     x1086 c_u_x5460_ -1
     x1086 c_u_x5514_ -1
     x1087 c_e_x4771_ -1
     x1087 c_u_x5190_ -1
     x1087 c_u_x5514_ -1
     x1088 c_e_x4771_ -1
     x1088 c_u_x5192_ -1
     x1088 c_u_x5822_ -1
     x1089 c_e_x4773_ -1
     x1089 c_u_x5008_ -1
     x1089 c_u_x5631_ -1
     x1089 c_u_x5721_ -1
     x1090 c_e_x4773_ -1
     x1090 c_u_x5038_ -1
     x1090 c_u_x5530_ -1
     x1090 c_u_x5548_ -1
     x1090 c_u_x5622_ -1
     x1090 c_u_x5659_ -1
     x1091 c_e_x4773_ -1
     x1091 c_u_x5040_ -1
     x1091 c_u_x5530_ -1
     x1091 c_u_x5631_ -1
     x1092 c_e_x4773_ -1
     x1092 c_u_x5042_ -1
     x1092 c_u_x5780_ -1
     x1093 c_e_x4773_ -1
     x1093 c_u_x5044_ -1
     x1093 c_u_x5780_ -1
     x1094 c_e_x4773_ -1
     x1094 c_u_x5062_ -1
     x1094 c_u_x5540_ -1
     x1094 c_u_x5617_ -1
     x1095 c_e_x4773_ -1
     x1095 c_u_x5064_ -1
     x1095 c_u_x5557_ -1
     x1095 c_u_x5622_ -1
     x1096 c_e_x4773_ -1
     x1096 c_u_x5066_ -1
     x1096 c_u_x5557_ -1
     x1096 c_u_x5751_ -1
     x1096 c_u_x5771_ -1
     x1096 c_u_x5817_ -1
     x1097 c_e_x4773_ -1
     x1097 c_u_x5068_ -1
     x1098 c_e_x4773_ -1
     x1098 c_u_x5070_ -1
     x1098 c_u_x5674_ -1
     x1099 c_e_x4773_ -1
     x1099 c_u_x5092_ -1
     x1099 c_u_x5540_ -1
     x1099 c_u_x5637_ -1
     x1099 c_u_x5778_ -1
     x1100 c_e_x4773_ -1
     x1100 c_u_x5094_ -1
     x1100 c_u_x5524_ -1
     x1100 c_u_x5778_ -1
     x1101 c_e_x4773_ -1
     x1101 c_u_x5096_ -1
     x1101 c_u_x5524_ -1
     x1101 c_u_x5526_ -1
     x1101 c_u_x5751_ -1
     x1101 c_u_x5771_ -1
     x1101 c_u_x5817_ -1
     x1102 c_e_x4773_ -1
     x1102 c_u_x5098_ -1
     x1103 c_e_x4773_ -1
     x1103 c_u_x5100_ -1
     x1103 c_u_x5477_ -1
     x1104 c_e_x4773_ -1
     x1104 c_u_x5124_ -1
     x1104 c_u_x5538_ -1
     x1105 c_e_x4773_ -1
     x1105 c_u_x5126_ -1
     x1105 c_u_x5645_ -1
     x1105 c_u_x5670_ -1
     x1105 c_u_x5738_ -1
     x1106 c_e_x4773_ -1
     x1106 c_u_x5128_ -1
     x1106 c_u_x5526_ -1
     x1106 c_u_x5645_ -1
     x1106 c_u_x5738_ -1
     x1107 c_e_x4773_ -1
     x1107 c_u_x5130_ -1
     x1108 c_e_x4773_ -1
     x1108 c_u_x5132_ -1
     x1108 c_u_x5477_ -1
     x1109 c_e_x4773_ -1
     x1109 c_u_x5162_ -1
     x1109 c_u_x5670_ -1
     x1110 c_e_x4773_ -1
     x1110 c_u_x5164_ -1
     x1111 c_e_x4773_ -1
     x1111 c_u_x5166_ -1
     x1111 c_u_x5804_ -1
     x1112 c_e_x4775_ -1
     x1112 c_u_x5040_ -1
     x1112 c_u_x5530_ -1
     x1112 c_u_x5631_ -1
     x1113 c_e_x4775_ -1
     x1113 c_u_x5042_ -1
     x1113 c_u_x5780_ -1
     x1114 c_e_x4775_ -1
     x1114 c_u_x5044_ -1
     x1114 c_u_x5780_ -1
     x1115 c_e_x4775_ -1
     x1115 c_u_x5064_ -1
     x1115 c_u_x5557_ -1
     x1115 c_u_x5622_ -1
     x1116 c_e_x4775_ -1
     x1116 c_u_x5066_ -1
     x1116 c_u_x5557_ -1
     x1116 c_u_x5751_ -1
     x1116 c_u_x5771_ -1
     x1117 c_e_x4775_ -1
     x1117 c_u_x5068_ -1
     x1118 c_e_x4775_ -1
     x1118 c_u_x5070_ -1
     x1118 c_u_x5674_ -1
     x1119 c_e_x4775_ -1
     x1119 c_u_x5072_ -1
     x1119 c_u_x5674_ -1
     x1120 c_e_x4775_ -1
     x1120 c_u_x5094_ -1
     x1120 c_u_x5524_ -1
     x1120 c_u_x5778_ -1
     x1121 c_e_x4775_ -1
     x1121 c_u_x5096_ -1
     x1121 c_u_x5524_ -1
     x1121 c_u_x5526_ -1
     x1121 c_u_x5751_ -1
     x1121 c_u_x5771_ -1
     x1121 c_u_x5817_ -1
     x1122 c_e_x4775_ -1
     x1122 c_u_x5098_ -1
     x1123 c_e_x4775_ -1
     x1123 c_u_x5100_ -1
     x1123 c_u_x5477_ -1
     x1124 c_e_x4775_ -1
     x1124 c_u_x5102_ -1
     x1125 c_e_x4775_ -1
     x1125 c_u_x5126_ -1
     x1125 c_u_x5645_ -1
     x1125 c_u_x5670_ -1
     x1125 c_u_x5738_ -1
     x1126 c_e_x4775_ -1
     x1126 c_u_x5128_ -1
     x1126 c_u_x5645_ -1
     x1126 c_u_x5738_ -1
     x1127 c_e_x4775_ -1
     x1127 c_u_x5130_ -1
     x1127 c_u_x5804_ -1
     x1128 c_e_x4775_ -1
     x1128 c_u_x5132_ -1
     x1128 c_u_x5477_ -1
     x1129 c_e_x4775_ -1
     x1129 c_u_x5134_ -1
     x1130 c_e_x4775_ -1
     x1130 c_u_x5162_ -1
     x1130 c_u_x5670_ -1
     x1131 c_e_x4775_ -1
     x1131 c_u_x5164_ -1
     x1132 c_e_x4775_ -1
     x1132 c_u_x5166_ -1
     x1132 c_u_x5804_ -1
     x1133 c_e_x4775_ -1
     x1133 c_u_x5168_ -1
     x1134 c_e_x4775_ -1
     x1134 c_u_x5170_ -1
     x1135 c_e_x4775_ -1
     x1135 c_u_x5194_ -1
     x1136 c_e_x4777_ -1
     x1136 c_u_x5066_ -1
     x1136 c_u_x5557_ -1
     x1136 c_u_x5751_ -1
     x1136 c_u_x5771_ -1
     x1137 c_e_x4777_ -1
     x1137 c_u_x5068_ -1
     x1138 c_e_x4777_ -1
     x1138 c_u_x5070_ -1
     x1138 c_u_x5674_ -1
     x1139 c_e_x4777_ -1
     x1139 c_u_x5072_ -1
     x1139 c_u_x5674_ -1
     x1140 c_e_x4777_ -1
     x1140 c_u_x5074_ -1
     x1141 c_e_x4777_ -1
     x1141 c_u_x5096_ -1
     x1141 c_u_x5524_ -1
     x1141 c_u_x5526_ -1
     x1141 c_u_x5771_ -1
     x1141 c_u_x5817_ -1
     x1142 c_e_x4777_ -1
     x1142 c_u_x5098_ -1
     x1143 c_e_x4777_ -1
     x1143 c_u_x5100_ -1
     x1144 c_e_x4777_ -1
     x1144 c_u_x5102_ -1
     x1145 c_e_x4777_ -1
     x1145 c_u_x5104_ -1
     x1146 c_e_x4777_ -1
     x1146 c_u_x5128_ -1
     x1146 c_u_x5645_ -1
     x1147 c_e_x4777_ -1
     x1147 c_u_x5130_ -1
     x1148 c_e_x4777_ -1
     x1148 c_u_x5132_ -1
     x1148 c_u_x5477_ -1
     x1149 c_e_x4777_ -1
     x1149 c_u_x5134_ -1
     x1150 c_e_x4777_ -1
     x1150 c_u_x5136_ -1
     x1151 c_e_x4777_ -1
     x1151 c_u_x5164_ -1
     x1152 c_e_x4777_ -1
     x1152 c_u_x5166_ -1
     x1152 c_u_x5804_ -1
     x1153 c_e_x4777_ -1
     x1153 c_u_x5168_ -1
     x1154 c_e_x4777_ -1
     x1154 c_u_x5170_ -1
     x1155 c_e_x4777_ -1
     x1155 c_u_x5172_ -1
     x1156 c_e_x4777_ -1
     x1156 c_u_x5194_ -1
     x1157 c_e_x4777_ -1
     x1157 c_u_x5196_ -1
     x1158 c_e_x4777_ -1
     x1158 c_u_x5198_ -1
     x1159 c_e_x4779_ -1
     x1159 c_u_x5070_ -1
     x1159 c_u_x5674_ -1
     x1160 c_e_x4779_ -1
     x1160 c_u_x5072_ -1
     x1160 c_u_x5674_ -1
     x1161 c_e_x4779_ -1
     x1161 c_u_x5074_ -1
     x1162 c_e_x4779_ -1
     x1162 c_u_x5098_ -1
     x1163 c_e_x4779_ -1
     x1163 c_u_x5100_ -1
     x1163 c_u_x5477_ -1
     x1164 c_e_x4779_ -1
     x1164 c_u_x5102_ -1
     x1165 c_e_x4779_ -1
     x1165 c_u_x5104_ -1
     x1166 c_e_x4779_ -1
     x1166 c_u_x5106_ -1
     x1167 c_e_x4779_ -1
     x1167 c_u_x5130_ -1
     x1167 c_u_x5804_ -1
     x1168 c_e_x4779_ -1
     x1168 c_u_x5132_ -1
     x1168 c_u_x5477_ -1
     x1169 c_e_x4779_ -1
     x1169 c_u_x5134_ -1
     x1170 c_e_x4779_ -1
     x1170 c_u_x5136_ -1
     x1171 c_e_x4779_ -1
     x1171 c_u_x5138_ -1
     x1172 c_e_x4779_ -1
     x1172 c_u_x5166_ -1
     x1172 c_u_x5804_ -1
     x1173 c_e_x4779_ -1
     x1173 c_u_x5168_ -1
     x1174 c_e_x4779_ -1
     x1174 c_u_x5170_ -1
     x1175 c_e_x4779_ -1
     x1175 c_u_x5172_ -1
     x1176 c_e_x4779_ -1
     x1176 c_u_x5174_ -1
     x1177 c_e_x4779_ -1
     x1177 c_u_x5194_ -1
     x1178 c_e_x4779_ -1
     x1178 c_u_x5196_ -1
     x1179 c_e_x4779_ -1
     x1179 c_u_x5198_ -1
     x1180 c_e_x4779_ -1
     x1180 c_u_x5200_ -1
     x1181 c_e_x4779_ -1
     x1181 c_u_x5202_ -1
     x1182 c_e_x4779_ -1
     x1182 c_u_x5216_ -1
     x1183 c_e_x4779_ -1
     x1183 c_u_x5218_ -1
     x1184 c_e_x4781_ -1
     x1184 c_u_x5100_ -1
     x1184 c_u_x5477_ -1
     x1185 c_e_x4781_ -1
     x1185 c_u_x5102_ -1
     x1186 c_e_x4781_ -1
     x1186 c_u_x5104_ -1
     x1187 c_e_x4781_ -1
     x1187 c_u_x5106_ -1
     x1188 c_e_x4781_ -1
     x1188 c_u_x5132_ -1
     x1188 c_u_x5477_ -1
     x1189 c_e_x4781_ -1
     x1189 c_u_x5134_ -1
     x1190 c_e_x4781_ -1
     x1190 c_u_x5136_ -1
     x1191 c_e_x4781_ -1
     x1191 c_u_x5138_ -1
     x1192 c_e_x4781_ -1
     x1192 c_u_x5140_ -1
     x1193 c_e_x4781_ -1
     x1193 c_u_x5168_ -1
     x1194 c_e_x4781_ -1
     x1194 c_u_x5170_ -1
     x1195 c_e_x4781_ -1
     x1195 c_u_x5172_ -1
     x1196 c_e_x4781_ -1
     x1196 c_u_x5174_ -1
     x1197 c_e_x4781_ -1
     x1197 c_u_x5176_ -1
     x1198 c_e_x4781_ -1
     x1198 c_u_x5196_ -1
     x1199 c_e_x4781_ -1
     x1199 c_u_x5198_ -1
     x1200 c_e_x4781_ -1
     x1200 c_u_x5200_ -1
     x1201 c_e_x4781_ -1
     x1201 c_u_x5202_ -1
     x1202 c_e_x4781_ -1
     x1202 c_u_x5204_ -1
     x1203 c_e_x4781_ -1
     x1203 c_u_x5216_ -1
     x1204 c_e_x4781_ -1
     x1204 c_u_x5218_ -1
     x1205 c_e_x4781_ -1
     x1205 c_u_x5220_ -1
     x1206 c_e_x4781_ -1
     x1206 c_u_x5222_ -1
     x1207 c_e_x4783_ -1
     x1207 c_u_x5104_ -1
     x1208 c_e_x4783_ -1
     x1208 c_u_x5106_ -1
     x1209 x4687 1.8423847238302142e-05
     x1209 c_e_x4783_ -1
     x1210 c_e_x4783_ -1
     x1210 c_u_x5134_ -1
     x1211 c_e_x4783_ -1
     x1211 c_u_x5136_ -1
     x1212 c_e_x4783_ -1
     x1212 c_u_x5138_ -1
     x1213 c_e_x4783_ -1
     x1213 c_u_x5140_ -1
     x1214 c_e_x4783_ -1
     x1214 c_u_x5142_ -1
     x1215 c_e_x4783_ -1
     x1215 c_u_x5168_ -1
     x1216 c_e_x4783_ -1
     x1216 c_u_x5170_ -1
     x1217 c_e_x4783_ -1
     x1217 c_u_x5172_ -1
     x1218 c_e_x4783_ -1
     x1218 c_u_x5174_ -1
     x1219 c_e_x4783_ -1
     x1219 c_u_x5176_ -1
     x1220 c_e_x4783_ -1
     x1220 c_u_x5178_ -1
     x1221 c_e_x4783_ -1
     x1221 c_u_x5198_ -1
     x1222 c_e_x4783_ -1
     x1222 c_u_x5200_ -1
     x1223 c_e_x4783_ -1
     x1223 c_u_x5202_ -1
     x1224 c_e_x4783_ -1
     x1224 c_u_x5204_ -1
     x1225 c_e_x4783_ -1
     x1225 c_u_x5206_ -1
     x1226 c_e_x4783_ -1
     x1226 c_u_x5218_ -1
     x1227 c_e_x4783_ -1
     x1227 c_u_x5220_ -1
     x1228 c_e_x4783_ -1
     x1228 c_u_x5222_ -1
     x1229 c_e_x4783_ -1
     x1229 c_u_x5224_ -1
     x1230 c_e_x4783_ -1
     x1230 c_u_x5226_ -1
     x1231 c_e_x4783_ -1
     x1231 c_u_x5238_ -1
     x1232 c_e_x4783_ -1
     x1232 c_u_x5240_ -1
     x1233 c_e_x4785_ -1
     x1233 c_u_x5136_ -1
     x1234 c_e_x4785_ -1
     x1234 c_u_x5138_ -1
     x1235 c_e_x4785_ -1
     x1235 c_u_x5140_ -1
     x1236 c_e_x4785_ -1
     x1236 c_u_x5142_ -1
     x1237 c_e_x4785_ -1
     x1237 c_u_x5172_ -1
     x1238 c_e_x4785_ -1
     x1238 c_u_x5174_ -1
     x1239 c_e_x4785_ -1
     x1239 c_u_x5176_ -1
     x1240 c_e_x4785_ -1
     x1240 c_u_x5178_ -1
     x1241 c_e_x4785_ -1
     x1241 c_u_x5180_ -1
     x1242 c_e_x4785_ -1
     x1242 c_u_x5198_ -1
     x1243 c_e_x4785_ -1
     x1243 c_u_x5200_ -1
     x1244 c_e_x4785_ -1
     x1244 c_u_x5202_ -1
     x1245 c_e_x4785_ -1
     x1245 c_u_x5204_ -1
     x1246 c_e_x4785_ -1
     x1246 c_u_x5206_ -1
     x1247 c_e_x4785_ -1
     x1247 c_u_x5208_ -1
     x1248 c_e_x4785_ -1
     x1248 c_u_x5220_ -1
     x1249 c_e_x4785_ -1
     x1249 c_u_x5222_ -1
     x1250 c_e_x4785_ -1
     x1250 c_u_x5224_ -1
     x1251 c_e_x4785_ -1
     x1251 c_u_x5226_ -1
     x1252 c_e_x4785_ -1
     x1252 c_u_x5228_ -1
     x1253 c_e_x4785_ -1
     x1253 c_u_x5238_ -1
     x1254 c_e_x4785_ -1
     x1254 c_u_x5240_ -1
     x1255 c_e_x4785_ -1
     x1255 c_u_x5242_ -1
     x1256 c_e_x4785_ -1
     x1256 c_u_x5244_ -1
     x1257 c_e_x4787_ -1
     x1257 c_u_x5140_ -1
     x1258 c_e_x4787_ -1
     x1258 c_u_x5142_ -1
     x1259 c_e_x4787_ -1
     x1259 c_u_x5174_ -1
     x1260 c_e_x4787_ -1
     x1260 c_u_x5176_ -1
     x1261 c_e_x4787_ -1
     x1261 c_u_x5178_ -1
     x1262 c_e_x4787_ -1
     x1262 c_u_x5180_ -1
     x1263 c_e_x4787_ -1
     x1263 c_u_x5200_ -1
     x1264 c_e_x4787_ -1
     x1264 c_u_x5202_ -1
     x1265 c_e_x4787_ -1
     x1265 c_u_x5204_ -1
     x1266 c_e_x4787_ -1
     x1266 c_u_x5206_ -1
     x1267 c_e_x4787_ -1
     x1267 c_u_x5208_ -1
     x1268 c_e_x4787_ -1
     x1268 c_u_x5210_ -1
     x1269 c_e_x4787_ -1
     x1269 c_u_x5220_ -1
     x1270 c_e_x4787_ -1
     x1270 c_u_x5222_ -1
     x1271 c_e_x4787_ -1
     x1271 c_u_x5224_ -1
     x1272 c_e_x4787_ -1
     x1272 c_u_x5226_ -1
     x1273 c_e_x4787_ -1
     x1273 c_u_x5228_ -1
     x1274 c_e_x4787_ -1
     x1274 c_u_x5230_ -1
     x1275 c_e_x4787_ -1
     x1275 c_u_x5240_ -1
     x1276 c_e_x4787_ -1
     x1276 c_u_x5242_ -1
     x1277 c_e_x4787_ -1
     x1277 c_u_x5244_ -1
     x1278 c_e_x4787_ -1
     x1278 c_u_x5246_ -1
     x1279 c_e_x4787_ -1
     x1279 c_u_x5260_ -1
     x1280 c_e_x4787_ -1
     x1280 c_u_x5262_ -1
     x1281 c_e_x4789_ -1
     x1281 c_u_x5176_ -1
     x1282 c_e_x4789_ -1
     x1282 c_u_x5178_ -1
     x1283 c_e_x4789_ -1
     x1283 c_u_x5180_ -1
     x1284 c_e_x4789_ -1
     x1284 c_u_x5182_ -1
     x1285 c_e_x4789_ -1
     x1285 c_u_x5202_ -1
     x1286 c_e_x4789_ -1
     x1286 c_u_x5204_ -1
     x1287 c_e_x4789_ -1
     x1287 c_u_x5206_ -1
     x1288 c_e_x4789_ -1
     x1288 c_u_x5208_ -1
     x1289 c_e_x4789_ -1
     x1289 c_u_x5210_ -1
     x1290 c_e_x4789_ -1
     x1290 c_u_x5212_ -1
     x1291 c_e_x4789_ -1
     x1291 c_u_x5222_ -1
     x1292 c_e_x4789_ -1
     x1292 c_u_x5224_ -1
     x1293 c_e_x4789_ -1
     x1293 c_u_x5226_ -1
     x1294 c_e_x4789_ -1
     x1294 c_u_x5228_ -1
     x1295 c_e_x4789_ -1
     x1295 c_u_x5230_ -1
     x1296 c_e_x4789_ -1
     x1296 c_u_x5232_ -1
     x1297 c_e_x4789_ -1
     x1297 c_u_x5240_ -1
     x1298 c_e_x4789_ -1
     x1298 c_u_x5242_ -1
     x1299 c_e_x4789_ -1
     x1299 c_u_x5244_ -1
     x1300 c_e_x4789_ -1
     x1300 c_u_x5246_ -1
     x1301 c_e_x4789_ -1
     x1301 c_u_x5248_ -1
     x1302 c_e_x4789_ -1
     x1302 c_u_x5250_ -1
     x1303 c_e_x4789_ -1
     x1303 c_u_x5260_ -1
     x1304 c_e_x4789_ -1
     x1304 c_u_x5262_ -1
     x1305 c_e_x4789_ -1
     x1305 c_u_x5264_ -1
     x1306 c_e_x4789_ -1
     x1306 c_u_x5266_ -1
     x1307 c_e_x4791_ -1
     x1307 c_u_x5180_ -1
     x1308 c_e_x4791_ -1
     x1308 c_u_x5182_ -1
     x1309 c_e_x4791_ -1
     x1309 c_u_x5206_ -1
     x1310 c_e_x4791_ -1
     x1310 c_u_x5208_ -1
     x1311 c_e_x4791_ -1
     x1311 c_u_x5210_ -1
     x1312 c_e_x4791_ -1
     x1312 c_u_x5212_ -1
     x1313 c_e_x4791_ -1
     x1313 c_u_x5224_ -1
     x1314 c_e_x4791_ -1
     x1314 c_u_x5226_ -1
     x1315 c_e_x4791_ -1
     x1315 c_u_x5228_ -1
     x1316 c_e_x4791_ -1
     x1316 c_u_x5230_ -1
     x1317 c_e_x4791_ -1
     x1317 c_u_x5232_ -1
     x1318 c_e_x4791_ -1
     x1318 c_u_x5234_ -1
     x1319 c_e_x4791_ -1
     x1319 c_u_x5242_ -1
     x1320 c_e_x4791_ -1
     x1320 c_u_x5244_ -1
     x1321 c_e_x4791_ -1
     x1321 c_u_x5246_ -1
     x1322 c_e_x4791_ -1
     x1322 c_u_x5248_ -1
     x1323 c_e_x4791_ -1
     x1323 c_u_x5250_ -1
     x1324 c_e_x4791_ -1
     x1324 c_u_x5252_ -1
     x1325 c_e_x4791_ -1
     x1325 c_u_x5262_ -1
     x1326 c_e_x4791_ -1
     x1326 c_u_x5264_ -1
     x1327 c_e_x4791_ -1
     x1327 c_u_x5266_ -1
     x1328 c_e_x4791_ -1
     x1328 c_u_x5268_ -1
     x1329 c_e_x4791_ -1
     x1329 c_u_x5282_ -1
     x1330 c_e_x4791_ -1
     x1330 c_u_x5284_ -1
     x1331 c_e_x4793_ -1
     x1331 c_u_x5208_ -1
     x1332 c_e_x4793_ -1
     x1332 c_u_x5210_ -1
     x1333 c_e_x4793_ -1
     x1333 c_u_x5212_ -1
     x1334 c_e_x4793_ -1
     x1334 c_u_x5214_ -1
     x1335 c_e_x4793_ -1
     x1335 c_u_x5226_ -1
     x1336 c_e_x4793_ -1
     x1336 c_u_x5228_ -1
     x1337 c_e_x4793_ -1
     x1337 c_u_x5230_ -1
     x1338 c_e_x4793_ -1
     x1338 c_u_x5232_ -1
     x1339 c_e_x4793_ -1
     x1339 c_u_x5234_ -1
     x1340 c_e_x4793_ -1
     x1340 c_u_x5244_ -1
     x1341 c_e_x4793_ -1
     x1341 c_u_x5246_ -1
     x1342 c_e_x4793_ -1
     x1342 c_u_x5248_ -1
     x1343 c_e_x4793_ -1
     x1343 c_u_x5250_ -1
     x1344 c_e_x4793_ -1
     x1344 c_u_x5252_ -1
     x1345 c_e_x4793_ -1
     x1345 c_u_x5254_ -1
     x1346 c_e_x4793_ -1
     x1346 c_u_x5262_ -1
     x1347 c_e_x4793_ -1
     x1347 c_u_x5264_ -1
     x1348 c_e_x4793_ -1
     x1348 c_u_x5266_ -1
     x1349 c_e_x4793_ -1
     x1349 c_u_x5268_ -1
     x1350 c_e_x4793_ -1
     x1350 c_u_x5270_ -1
     x1351 c_e_x4793_ -1
     x1351 c_u_x5282_ -1
     x1352 c_e_x4793_ -1
     x1352 c_u_x5284_ -1
     x1353 c_e_x4793_ -1
     x1353 c_u_x5286_ -1
     x1354 c_e_x4793_ -1
     x1354 c_u_x5288_ -1
     x1355 c_e_x4795_ -1
     x1355 c_u_x5212_ -1
     x1356 c_e_x4795_ -1
     x1356 c_u_x5214_ -1
     x1357 c_e_x4795_ -1
     x1357 c_u_x5228_ -1
     x1358 c_e_x4795_ -1
     x1358 c_u_x5230_ -1
     x1359 c_e_x4795_ -1
     x1359 c_u_x5232_ -1
     x1360 c_e_x4795_ -1
     x1360 c_u_x5234_ -1
     x1361 c_e_x4795_ -1
     x1361 c_u_x5236_ -1
     x1362 c_e_x4795_ -1
     x1362 c_u_x5246_ -1
     x1363 c_e_x4795_ -1
     x1363 c_u_x5248_ -1
     x1364 c_e_x4795_ -1
     x1364 c_u_x5250_ -1
     x1365 c_e_x4795_ -1
     x1365 c_u_x5252_ -1
     x1366 c_e_x4795_ -1
     x1366 c_u_x5254_ -1
     x1367 c_e_x4795_ -1
     x1367 c_u_x5264_ -1
     x1368 c_e_x4795_ -1
     x1368 c_u_x5266_ -1
     x1369 c_e_x4795_ -1
     x1369 c_u_x5268_ -1
     x1370 c_e_x4795_ -1
     x1370 c_u_x5270_ -1
     x1371 c_e_x4795_ -1
     x1371 c_u_x5272_ -1
     x1372 c_e_x4795_ -1
     x1372 c_u_x5282_ -1
     x1373 c_e_x4795_ -1
     x1373 c_u_x5284_ -1
     x1374 c_e_x4795_ -1
     x1374 c_u_x5286_ -1
     x1375 c_e_x4795_ -1
     x1375 c_u_x5288_ -1
     x1376 c_e_x4795_ -1
     x1376 c_u_x5290_ -1
     x1377 x4687 1.8423847238302142e-05
     x1377 c_e_x4795_ -1
     x1378 c_e_x4795_ -1
     x1378 c_u_x5302_ -1
     x1379 c_e_x4795_ -1
     x1379 c_u_x5304_ -1
     x1380 c_e_x4797_ -1
     x1380 c_u_x5232_ -1
     x1381 c_e_x4797_ -1
     x1381 c_u_x5234_ -1
     x1382 c_e_x4797_ -1
     x1382 c_u_x5236_ -1
     x1383 c_e_x4797_ -1
     x1383 c_u_x5248_ -1
     x1384 c_e_x4797_ -1
     x1384 c_u_x5250_ -1
     x1385 c_e_x4797_ -1
     x1385 c_u_x5252_ -1
     x1386 c_e_x4797_ -1
     x1386 c_u_x5254_ -1
     x1387 c_e_x4797_ -1
     x1387 c_u_x5256_ -1
     x1388 c_e_x4797_ -1
     x1388 c_u_x5266_ -1
     x1389 c_e_x4797_ -1
     x1389 c_u_x5268_ -1
     x1390 c_e_x4797_ -1
     x1390 c_u_x5270_ -1
     x1391 c_e_x4797_ -1
     x1391 c_u_x5272_ -1
     x1392 c_e_x4797_ -1
     x1392 c_u_x5274_ -1
     x1393 c_e_x4797_ -1
     x1393 c_u_x5284_ -1
     x1394 c_e_x4797_ -1
     x1394 c_u_x5286_ -1
     x1395 c_e_x4797_ -1
     x1395 c_u_x5288_ -1
     x1396 c_e_x4797_ -1
     x1396 c_u_x5290_ -1
     x1397 c_e_x4797_ -1
     x1397 c_u_x5292_ -1
     x1398 c_e_x4797_ -1
     x1398 c_u_x5302_ -1
     x1399 c_e_x4797_ -1
     x1399 c_u_x5304_ -1
     x1400 c_e_x4797_ -1
     x1400 c_u_x5306_ -1
     x1401 c_e_x4797_ -1
     x1401 c_u_x5308_ -1
     x1402 c_e_x4799_ -1
     x1402 c_u_x5234_ -1
     x1403 c_e_x4799_ -1
     x1403 c_u_x5236_ -1
     x1404 x4687 1.8423847238302142e-05
     x1404 c_e_x4799_ -1
     x1405 c_e_x4799_ -1
     x1405 c_u_x5250_ -1
     x1406 c_e_x4799_ -1
     x1406 c_u_x5252_ -1
     x1407 c_e_x4799_ -1
     x1407 c_u_x5254_ -1
     x1408 c_e_x4799_ -1
     x1408 c_u_x5256_ -1
     x1409 c_e_x4799_ -1
     x1409 c_u_x5258_ -1
     x1410 c_e_x4799_ -1
     x1410 c_u_x5268_ -1
     x1411 c_e_x4799_ -1
     x1411 c_u_x5270_ -1
     x1412 c_e_x4799_ -1
     x1412 c_u_x5272_ -1
     x1413 c_e_x4799_ -1
     x1413 c_u_x5274_ -1
     x1414 c_e_x4799_ -1
     x1414 c_u_x5276_ -1
     x1415 c_e_x4799_ -1
     x1415 c_u_x5286_ -1
     x1416 c_e_x4799_ -1
     x1416 c_u_x5288_ -1
     x1417 c_e_x4799_ -1
     x1417 c_u_x5290_ -1
     x1418 c_e_x4799_ -1
     x1418 c_u_x5292_ -1
     x1419 c_e_x4799_ -1
     x1419 c_u_x5294_ -1
     x1420 c_e_x4799_ -1
     x1420 c_u_x5302_ -1
     x1421 c_e_x4799_ -1
     x1421 c_u_x5304_ -1
     x1422 c_e_x4799_ -1
     x1422 c_u_x5306_ -1
     x1423 c_e_x4799_ -1
     x1423 c_u_x5308_ -1
     x1424 c_e_x4799_ -1
     x1424 c_u_x5310_ -1
     x1425 c_e_x4799_ -1
     x1425 c_u_x5322_ -1
     x1426 c_e_x4799_ -1
     x1426 c_u_x5324_ -1
     x1427 c_e_x4799_ -1
     x1427 c_u_x5326_ -1
     x1428 c_e_x4801_ -1
     x1428 c_u_x5254_ -1
     x1429 c_e_x4801_ -1
     x1429 c_u_x5256_ -1
     x1430 c_e_x4801_ -1
     x1430 c_u_x5258_ -1
     x1431 c_e_x4801_ -1
     x1431 c_u_x5270_ -1
     x1432 c_e_x4801_ -1
     x1432 c_u_x5272_ -1
     x1433 c_e_x4801_ -1
     x1433 c_u_x5274_ -1
     x1434 c_e_x4801_ -1
     x1434 c_u_x5276_ -1
     x1435 c_e_x4801_ -1
     x1435 c_u_x5278_ -1
     x1436 c_e_x4801_ -1
     x1436 c_u_x5288_ -1
     x1437 c_e_x4801_ -1
     x1437 c_u_x5290_ -1
     x1438 c_e_x4801_ -1
     x1438 c_u_x5292_ -1
     x1439 c_e_x4801_ -1
     x1439 c_u_x5294_ -1
     x1440 c_e_x4801_ -1
     x1440 c_u_x5296_ -1
     x1441 c_e_x4801_ -1
     x1441 c_u_x5304_ -1
     x1442 c_e_x4801_ -1
     x1442 c_u_x5306_ -1
     x1443 c_e_x4801_ -1
     x1443 c_u_x5308_ -1
     x1444 c_e_x4801_ -1
     x1444 c_u_x5310_ -1
     x1445 c_e_x4801_ -1
     x1445 c_u_x5312_ -1
     x1446 c_e_x4801_ -1
     x1446 c_u_x5322_ -1
     x1447 c_e_x4801_ -1
     x1447 c_u_x5324_ -1
     x1448 c_e_x4801_ -1
     x1448 c_u_x5326_ -1
     x1449 c_e_x4801_ -1
     x1449 c_u_x5328_ -1
     x1450 c_e_x4801_ -1
     x1450 c_u_x5330_ -1
     x1451 c_e_x4803_ -1
     x1451 c_u_x5256_ -1
     x1452 c_e_x4803_ -1
     x1452 c_u_x5258_ -1
     x1453 c_e_x4803_ -1
     x1453 c_u_x5272_ -1
     x1454 c_e_x4803_ -1
     x1454 c_u_x5274_ -1
     x1455 c_e_x4803_ -1
     x1455 c_u_x5276_ -1
     x1456 c_e_x4803_ -1
     x1456 c_u_x5278_ -1
     x1457 c_e_x4803_ -1
     x1457 c_u_x5280_ -1
     x1458 c_e_x4803_ -1
     x1458 c_u_x5290_ -1
     x1459 c_e_x4803_ -1
     x1459 c_u_x5292_ -1
     x1460 c_e_x4803_ -1
     x1460 c_u_x5294_ -1
     x1461 c_e_x4803_ -1
     x1461 c_u_x5296_ -1
     x1462 c_e_x4803_ -1
     x1462 c_u_x5298_ -1
     x1463 c_e_x4803_ -1
     x1463 c_u_x5306_ -1
     x1464 c_e_x4803_ -1
     x1464 c_u_x5308_ -1
     x1465 c_e_x4803_ -1
     x1465 c_u_x5310_ -1
     x1466 c_e_x4803_ -1
     x1466 c_u_x5312_ -1
     x1467 c_e_x4803_ -1
     x1467 c_u_x5314_ -1
     x1468 c_e_x4803_ -1
     x1468 c_u_x5324_ -1
     x1469 c_e_x4803_ -1
     x1469 c_u_x5326_ -1
     x1470 c_e_x4803_ -1
     x1470 c_u_x5328_ -1
     x1471 c_e_x4803_ -1
     x1471 c_u_x5330_ -1
     x1472 c_e_x4803_ -1
     x1472 c_u_x5332_ -1
     x1473 c_e_x4803_ -1
     x1473 c_u_x5344_ -1
     x1474 c_e_x4803_ -1
     x1474 c_u_x5346_ -1
     x1475 c_e_x4803_ -1
     x1475 c_u_x5348_ -1
     x1476 c_e_x4805_ -1
     x1476 c_u_x5274_ -1
     x1477 c_e_x4805_ -1
     x1477 c_u_x5276_ -1
     x1478 c_e_x4805_ -1
     x1478 c_u_x5278_ -1
     x1479 c_e_x4805_ -1
     x1479 c_u_x5280_ -1
     x1480 c_e_x4805_ -1
     x1480 c_u_x5292_ -1
     x1481 c_e_x4805_ -1
     x1481 c_u_x5294_ -1
     x1482 c_e_x4805_ -1
     x1482 c_u_x5296_ -1
     x1483 c_e_x4805_ -1
     x1483 c_u_x5298_ -1
     x1484 c_e_x4805_ -1
     x1484 c_u_x5300_ -1
     x1485 c_e_x4805_ -1
     x1485 c_u_x5306_ -1
     x1486 c_e_x4805_ -1
     x1486 c_u_x5308_ -1
     x1487 c_e_x4805_ -1
     x1487 c_u_x5310_ -1
     x1488 c_e_x4805_ -1
     x1488 c_u_x5312_ -1
     x1489 c_e_x4805_ -1
     x1489 c_u_x5314_ -1
     x1490 c_e_x4805_ -1
     x1490 c_u_x5316_ -1
     x1491 c_e_x4805_ -1
     x1491 c_u_x5326_ -1
     x1492 c_e_x4805_ -1
     x1492 c_u_x5328_ -1
     x1493 c_e_x4805_ -1
     x1493 c_u_x5330_ -1
     x1494 c_e_x4805_ -1
     x1494 c_u_x5332_ -1
     x1495 c_e_x4805_ -1
     x1495 c_u_x5334_ -1
     x1496 c_e_x4805_ -1
     x1496 c_u_x5344_ -1
     x1497 c_e_x4805_ -1
     x1497 c_u_x5346_ -1
     x1498 c_e_x4805_ -1
     x1498 c_u_x5348_ -1
     x1499 c_e_x4805_ -1
     x1499 c_u_x5350_ -1
     x1500 c_e_x4807_ -1
     x1500 c_u_x5278_ -1
     x1501 c_e_x4807_ -1
     x1501 c_u_x5280_ -1
     x1502 c_e_x4807_ -1
     x1502 c_u_x5294_ -1
     x1503 c_e_x4807_ -1
     x1503 c_u_x5296_ -1
     x1504 c_e_x4807_ -1
     x1504 c_u_x5298_ -1
     x1505 c_e_x4807_ -1
     x1505 c_u_x5300_ -1
     x1506 c_e_x4807_ -1
     x1506 c_u_x5308_ -1
     x1507 c_e_x4807_ -1
     x1507 c_u_x5310_ -1
     x1508 c_e_x4807_ -1
     x1508 c_u_x5312_ -1
     x1509 c_e_x4807_ -1
     x1509 c_u_x5314_ -1
     x1510 c_e_x4807_ -1
     x1510 c_u_x5316_ -1
     x1511 c_e_x4807_ -1
     x1511 c_u_x5318_ -1
     x1512 c_e_x4807_ -1
     x1512 c_u_x5326_ -1
     x1513 c_e_x4807_ -1
     x1513 c_u_x5328_ -1
     x1514 c_e_x4807_ -1
     x1514 c_u_x5330_ -1
     x1515 c_e_x4807_ -1
     x1515 c_u_x5332_ -1
     x1516 c_e_x4807_ -1
     x1516 c_u_x5334_ -1
     x1517 c_e_x4807_ -1
     x1517 c_u_x5336_ -1
     x1518 c_e_x4807_ -1
     x1518 c_u_x5346_ -1
     x1519 c_e_x4807_ -1
     x1519 c_u_x5348_ -1
     x1520 c_e_x4807_ -1
     x1520 c_u_x5350_ -1
     x1521 c_e_x4807_ -1
     x1521 c_u_x5352_ -1
     x1522 c_e_x4807_ -1
     x1522 c_u_x5354_ -1
     x1523 c_e_x4807_ -1
     x1523 c_u_x5366_ -1
     x1524 c_e_x4807_ -1
     x1524 c_u_x5368_ -1
     x1525 c_e_x4807_ -1
     x1525 c_u_x5370_ -1
     x1526 c_e_x4809_ -1
     x1526 c_u_x5296_ -1
     x1527 c_e_x4809_ -1
     x1527 c_u_x5298_ -1
     x1528 c_e_x4809_ -1
     x1528 c_u_x5300_ -1
     x1529 x4687 1.8423847238302142e-05
     x1529 c_e_x4809_ -1
     x1530 c_e_x4809_ -1
     x1530 c_u_x5312_ -1
     x1531 c_e_x4809_ -1
     x1531 c_u_x5314_ -1
     x1532 c_e_x4809_ -1
     x1532 c_u_x5316_ -1
     x1533 c_e_x4809_ -1
     x1533 c_u_x5318_ -1
     x1534 c_e_x4809_ -1
     x1534 c_u_x5320_ -1
     x1535 c_e_x4809_ -1
     x1535 c_u_x5328_ -1
     x1536 c_e_x4809_ -1
     x1536 c_u_x5330_ -1
     x1537 c_e_x4809_ -1
     x1537 c_u_x5332_ -1
     x1538 c_e_x4809_ -1
     x1538 c_u_x5334_ -1
     x1539 c_e_x4809_ -1
     x1539 c_u_x5336_ -1
     x1540 c_e_x4809_ -1
     x1540 c_u_x5338_ -1
     x1541 c_e_x4809_ -1
     x1541 c_u_x5346_ -1
     x1542 c_e_x4809_ -1
     x1542 c_u_x5348_ -1
     x1543 c_e_x4809_ -1
     x1543 c_u_x5350_ -1
     x1544 c_e_x4809_ -1
     x1544 c_u_x5352_ -1
     x1545 c_e_x4809_ -1
     x1545 c_u_x5354_ -1
     x1546 c_e_x4809_ -1
     x1546 c_u_x5356_ -1
     x1547 c_e_x4809_ -1
     x1547 c_u_x5366_ -1
     x1548 c_e_x4809_ -1
     x1548 c_u_x5368_ -1
     x1549 c_e_x4809_ -1
     x1549 c_u_x5370_ -1
     x1550 c_e_x4809_ -1
     x1550 c_u_x5372_ -1
     x1551 c_e_x4811_ -1
     x1551 c_u_x5300_ -1
     x1552 c_e_x4811_ -1
     x1552 c_u_x5314_ -1
     x1553 c_e_x4811_ -1
     x1553 c_u_x5316_ -1
     x1554 c_e_x4811_ -1
     x1554 c_u_x5318_ -1
     x1555 c_e_x4811_ -1
     x1555 c_u_x5320_ -1
     x1556 c_e_x4811_ -1
     x1556 c_u_x5330_ -1
     x1557 c_e_x4811_ -1
     x1557 c_u_x5332_ -1
     x1558 c_e_x4811_ -1
     x1558 c_u_x5334_ -1
     x1559 c_e_x4811_ -1
     x1559 c_u_x5336_ -1
     x1560 c_e_x4811_ -1
     x1560 c_u_x5338_ -1
     x1561 c_e_x4811_ -1
     x1561 c_u_x5340_ -1
     x1562 c_e_x4811_ -1
     x1562 c_u_x5348_ -1
     x1563 c_e_x4811_ -1
     x1563 c_u_x5350_ -1
     x1564 c_e_x4811_ -1
     x1564 c_u_x5352_ -1
     x1565 c_e_x4811_ -1
     x1565 c_u_x5354_ -1
     x1566 c_e_x4811_ -1
     x1566 c_u_x5356_ -1
     x1567 c_e_x4811_ -1
     x1567 c_u_x5358_ -1
     x1568 c_e_x4811_ -1
     x1568 c_u_x5366_ -1
     x1569 c_e_x4811_ -1
     x1569 c_u_x5368_ -1
     x1570 c_e_x4811_ -1
     x1570 c_u_x5370_ -1
     x1571 c_e_x4811_ -1
     x1571 c_u_x5372_ -1
     x1572 c_e_x4811_ -1
     x1572 c_u_x5374_ -1
     x1573 x4687 1.8423847238302142e-05
     x1573 c_e_x4811_ -1
     x1574 c_e_x4811_ -1
     x1574 c_u_x5386_ -1
     x1575 c_e_x4811_ -1
     x1575 c_u_x5388_ -1
     x1576 c_e_x4811_ -1
     x1576 c_u_x5390_ -1
     x1577 c_e_x4813_ -1
     x1577 c_u_x5316_ -1
     x1578 c_e_x4813_ -1
     x1578 c_u_x5318_ -1
     x1579 c_e_x4813_ -1
     x1579 c_u_x5320_ -1
     x1580 x4687 1.8423847238302142e-05
     x1580 c_e_x4813_ -1
     x1581 c_e_x4813_ -1
     x1581 c_u_x5332_ -1
     x1582 c_e_x4813_ -1
     x1582 c_u_x5334_ -1
     x1583 c_e_x4813_ -1
     x1583 c_u_x5336_ -1
     x1584 c_e_x4813_ -1
     x1584 c_u_x5338_ -1
     x1585 c_e_x4813_ -1
     x1585 c_u_x5340_ -1
     x1586 c_e_x4813_ -1
     x1586 c_u_x5350_ -1
     x1587 c_e_x4813_ -1
     x1587 c_u_x5352_ -1
     x1588 c_e_x4813_ -1
     x1588 c_u_x5354_ -1
     x1589 c_e_x4813_ -1
     x1589 c_u_x5356_ -1
     x1590 c_e_x4813_ -1
     x1590 c_u_x5358_ -1
     x1591 c_e_x4813_ -1
     x1591 c_u_x5360_ -1
     x1592 c_e_x4813_ -1
     x1592 c_u_x5368_ -1
     x1593 c_e_x4813_ -1
     x1593 c_u_x5370_ -1
     x1594 c_e_x4813_ -1
     x1594 c_u_x5372_ -1
     x1595 c_e_x4813_ -1
     x1595 c_u_x5374_ -1
     x1596 c_e_x4813_ -1
     x1596 c_u_x5376_ -1
     x1597 c_e_x4813_ -1
     x1597 c_u_x5378_ -1
     x1598 c_e_x4813_ -1
     x1598 c_u_x5386_ -1
     x1599 c_e_x4813_ -1
     x1599 c_u_x5388_ -1
     x1600 c_e_x4813_ -1
     x1600 c_u_x5390_ -1
     x1601 c_e_x4813_ -1
     x1601 c_u_x5392_ -1
     x1602 c_e_x4813_ -1
     x1602 c_u_x5404_ -1
     x1603 c_e_x4813_ -1
     x1603 c_u_x5406_ -1
     x1604 c_e_x4815_ -1
     x1604 c_u_x5336_ -1
     x1605 c_e_x4815_ -1
     x1605 c_u_x5338_ -1
     x1606 c_e_x4815_ -1
     x1606 c_u_x5340_ -1
     x1607 c_e_x4815_ -1
     x1607 c_u_x5342_ -1
     x1608 c_e_x4815_ -1
     x1608 c_u_x5352_ -1
     x1609 c_e_x4815_ -1
     x1609 c_u_x5354_ -1
     x1610 c_e_x4815_ -1
     x1610 c_u_x5356_ -1
     x1611 c_e_x4815_ -1
     x1611 c_u_x5358_ -1
     x1612 c_e_x4815_ -1
     x1612 c_u_x5360_ -1
     x1613 c_e_x4815_ -1
     x1613 c_u_x5370_ -1
     x1614 c_e_x4815_ -1
     x1614 c_u_x5372_ -1
     x1615 c_e_x4815_ -1
     x1615 c_u_x5374_ -1
     x1616 c_e_x4815_ -1
     x1616 c_u_x5376_ -1
     x1617 c_e_x4815_ -1
     x1617 c_u_x5378_ -1
     x1618 c_e_x4815_ -1
     x1618 c_u_x5380_ -1
     x1619 c_e_x4815_ -1
     x1619 c_u_x5386_ -1
     x1620 c_e_x4815_ -1
     x1620 c_u_x5388_ -1
     x1621 c_e_x4815_ -1
     x1621 c_u_x5390_ -1
     x1622 c_e_x4815_ -1
     x1622 c_u_x5392_ -1
     x1623 c_e_x4815_ -1
     x1623 c_u_x5394_ -1
     x1624 c_e_x4815_ -1
     x1624 c_u_x5404_ -1
     x1625 c_e_x4815_ -1
     x1625 c_u_x5406_ -1
     x1626 c_e_x4815_ -1
     x1626 c_u_x5408_ -1
     x1627 c_e_x4815_ -1
     x1627 c_u_x5410_ -1
     x1628 c_e_x4817_ -1
     x1628 c_u_x5338_ -1
     x1629 c_e_x4817_ -1
     x1629 c_u_x5340_ -1
     x1630 c_e_x4817_ -1
     x1630 c_u_x5342_ -1
     x1631 c_e_x4817_ -1
     x1631 c_u_x5354_ -1
     x1632 c_e_x4817_ -1
     x1632 c_u_x5356_ -1
     x1633 c_e_x4817_ -1
     x1633 c_u_x5358_ -1
     x1634 c_e_x4817_ -1
     x1634 c_u_x5360_ -1
     x1635 c_e_x4817_ -1
     x1635 c_u_x5362_ -1
     x1636 c_e_x4817_ -1
     x1636 c_u_x5372_ -1
     x1637 c_e_x4817_ -1
     x1637 c_u_x5374_ -1
     x1638 c_e_x4817_ -1
     x1638 c_u_x5376_ -1
     x1639 c_e_x4817_ -1
     x1639 c_u_x5378_ -1
     x1640 c_e_x4817_ -1
     x1640 c_u_x5380_ -1
     x1641 c_e_x4817_ -1
     x1641 c_u_x5388_ -1
     x1642 c_e_x4817_ -1
     x1642 c_u_x5390_ -1
     x1643 c_e_x4817_ -1
     x1643 c_u_x5392_ -1
     x1644 c_e_x4817_ -1
     x1644 c_u_x5394_ -1
     x1645 c_e_x4817_ -1
     x1645 c_u_x5396_ -1
     x1646 c_e_x4817_ -1
     x1646 c_u_x5404_ -1
     x1647 c_e_x4817_ -1
     x1647 c_u_x5406_ -1
     x1648 c_e_x4817_ -1
     x1648 c_u_x5408_ -1
     x1649 c_e_x4817_ -1
     x1649 c_u_x5410_ -1
     x1650 c_e_x4817_ -1
     x1650 c_u_x5412_ -1
     x1650 c_u_x5844_ -1
     x1651 c_e_x4817_ -1
     x1651 c_u_x5420_ -1
     x1652 c_e_x4817_ -1
     x1652 c_u_x5422_ -1
     x1653 c_e_x4819_ -1
     x1653 c_u_x5358_ -1
     x1654 c_e_x4819_ -1
     x1654 c_u_x5360_ -1
     x1655 c_e_x4819_ -1
     x1655 c_u_x5362_ -1
     x1656 c_e_x4819_ -1
     x1656 c_u_x5364_ -1
     x1657 c_e_x4819_ -1
     x1657 c_u_x5374_ -1
     x1658 c_e_x4819_ -1
     x1658 c_u_x5376_ -1
     x1659 c_e_x4819_ -1
     x1659 c_u_x5378_ -1
     x1660 c_e_x4819_ -1
     x1660 c_u_x5380_ -1
     x1661 c_e_x4819_ -1
     x1661 c_u_x5382_ -1
     x1662 c_e_x4819_ -1
     x1662 c_u_x5390_ -1
     x1663 c_e_x4819_ -1
     x1663 c_u_x5392_ -1
     x1664 c_e_x4819_ -1
     x1664 c_u_x5394_ -1
     x1665 c_e_x4819_ -1
     x1665 c_u_x5396_ -1
     x1666 c_e_x4819_ -1
     x1666 c_u_x5398_ -1
     x1667 c_e_x4819_ -1
     x1667 c_u_x5406_ -1
     x1668 c_e_x4819_ -1
     x1668 c_u_x5408_ -1
     x1669 c_e_x4819_ -1
     x1669 c_u_x5410_ -1
     x1670 c_e_x4819_ -1
     x1670 c_u_x5412_ -1
     x1670 c_u_x5844_ -1
     x1671 c_e_x4819_ -1
     x1671 c_u_x5414_ -1
     x1671 c_u_x5844_ -1
     x1672 c_e_x4819_ -1
     x1672 c_u_x5420_ -1
     x1673 c_e_x4819_ -1
     x1673 c_u_x5422_ -1
     x1674 c_e_x4819_ -1
     x1674 c_u_x5424_ -1
     x1675 c_e_x4821_ -1
     x1675 c_u_x5360_ -1
     x1676 c_e_x4821_ -1
     x1676 c_u_x5362_ -1
     x1677 c_e_x4821_ -1
     x1677 c_u_x5364_ -1
     x1678 c_e_x4821_ -1
     x1678 c_u_x5376_ -1
     x1679 c_e_x4821_ -1
     x1679 c_u_x5378_ -1
     x1680 c_e_x4821_ -1
     x1680 c_u_x5380_ -1
     x1681 c_e_x4821_ -1
     x1681 c_u_x5382_ -1
     x1682 c_e_x4821_ -1
     x1682 c_u_x5384_ -1
     x1682 c_u_x5842_ -1
     x1683 c_e_x4821_ -1
     x1683 c_u_x5392_ -1
     x1684 c_e_x4821_ -1
     x1684 c_u_x5394_ -1
     x1685 c_e_x4821_ -1
     x1685 c_u_x5396_ -1
     x1686 c_e_x4821_ -1
     x1686 c_u_x5398_ -1
     x1687 c_e_x4821_ -1
     x1687 c_u_x5400_ -1
     x1687 c_u_x5842_ -1
     x1688 c_e_x4821_ -1
     x1688 c_u_x5408_ -1
     x1689 c_e_x4821_ -1
     x1689 c_u_x5410_ -1
     x1690 c_e_x4821_ -1
     x1690 c_u_x5412_ -1
     x1690 c_u_x5844_ -1
     x1691 c_e_x4821_ -1
     x1691 c_u_x5414_ -1
     x1691 c_u_x5844_ -1
     x1692 c_e_x4821_ -1
     x1692 c_u_x5416_ -1
     x1693 c_e_x4821_ -1
     x1693 c_u_x5420_ -1
     x1694 c_e_x4821_ -1
     x1694 c_u_x5422_ -1
     x1695 c_e_x4821_ -1
     x1695 c_u_x5424_ -1
     x1696 c_e_x4821_ -1
     x1696 c_u_x5426_ -1
     x1697 c_e_x4821_ -1
     x1697 c_u_x5428_ -1
     x1698 c_e_x4821_ -1
     x1698 c_u_x5432_ -1
     x1699 c_e_x4821_ -1
     x1699 c_u_x5434_ -1
     x1700 c_e_x4823_ -1
     x1700 c_u_x5378_ -1
     x1701 c_e_x4823_ -1
     x1701 c_u_x5380_ -1
     x1702 c_e_x4823_ -1
     x1702 c_u_x5382_ -1
     x1703 c_e_x4823_ -1
     x1703 c_u_x5384_ -1
     x1703 c_u_x5842_ -1
     x1704 c_e_x4823_ -1
     x1704 c_u_x5394_ -1
     x1705 c_e_x4823_ -1
     x1705 c_u_x5396_ -1
     x1706 c_e_x4823_ -1
     x1706 c_u_x5398_ -1
     x1707 c_e_x4823_ -1
     x1707 c_u_x5400_ -1
     x1707 c_u_x5842_ -1
     x1708 c_e_x4823_ -1
     x1708 c_u_x5402_ -1
     x1708 c_u_x5838_ -1
     x1709 c_e_x4823_ -1
     x1709 c_u_x5410_ -1
     x1710 c_e_x4823_ -1
     x1710 c_u_x5412_ -1
     x1710 c_u_x5844_ -1
     x1711 c_e_x4823_ -1
     x1711 c_u_x5414_ -1
     x1711 c_u_x5844_ -1
     x1712 c_e_x4823_ -1
     x1712 c_u_x5416_ -1
     x1713 c_e_x4823_ -1
     x1713 c_u_x5418_ -1
     x1714 c_e_x4823_ -1
     x1714 c_u_x5422_ -1
     x1715 c_e_x4823_ -1
     x1715 c_u_x5424_ -1
     x1716 c_e_x4823_ -1
     x1716 c_u_x5426_ -1
     x1717 c_e_x4823_ -1
     x1717 c_u_x5428_ -1
     x1718 c_e_x4823_ -1
     x1718 c_u_x5430_ -1
     x1719 c_e_x4823_ -1
     x1719 c_u_x5432_ -1
     x1720 c_e_x4823_ -1
     x1720 c_u_x5434_ -1
     x1721 c_e_x4823_ -1
     x1721 c_u_x5436_ -1
     x1721 c_u_x5840_ -1
     x1722 c_e_x4825_ -1
     x1722 c_u_x5382_ -1
     x1723 c_e_x4825_ -1
     x1723 c_u_x5384_ -1
     x1723 c_u_x5842_ -1
     x1724 x4687 1.8423847238302142e-05
     x1724 c_e_x4825_ -1
     x1724 c_u_x5838_ -1
     x1725 c_e_x4825_ -1
     x1725 c_u_x5396_ -1
     x1726 c_e_x4825_ -1
     x1726 c_u_x5398_ -1
     x1727 c_e_x4825_ -1
     x1727 c_u_x5400_ -1
     x1727 c_u_x5842_ -1
     x1728 c_e_x4825_ -1
     x1728 c_u_x5402_ -1
     x1728 c_u_x5838_ -1
     x1729 x4687 1.8423847238302142e-05
     x1729 c_e_x4825_ -1
     x1730 c_e_x4825_ -1
     x1730 c_u_x5412_ -1
     x1730 c_u_x5844_ -1
     x1731 c_e_x4825_ -1
     x1731 c_u_x5414_ -1
     x1731 c_u_x5844_ -1
     x1732 c_e_x4825_ -1
     x1732 c_u_x5416_ -1
     x1733 c_e_x4825_ -1
     x1733 c_u_x5418_ -1
     x1734 x4687 1.8423847238302142e-05
     x1734 c_e_x4825_ -1
     x1735 c_e_x4825_ -1
     x1735 c_u_x5424_ -1
     x1736 c_e_x4825_ -1
     x1736 c_u_x5426_ -1
     x1737 c_e_x4825_ -1
     x1737 c_u_x5428_ -1
     x1738 c_e_x4825_ -1
     x1738 c_u_x5430_ -1
     x1739 x4687 1.8423847238302142e-05
     x1739 c_e_x4825_ -1
     x1740 c_e_x4825_ -1
     x1740 c_u_x5432_ -1
     x1741 c_e_x4825_ -1
     x1741 c_u_x5434_ -1
     x1742 c_e_x4825_ -1
     x1742 c_u_x5436_ -1
     x1742 c_u_x5840_ -1
     x1743 x4687 0.00056008495604438534
     x1743 c_e_x4825_ -1
     x1744 x4687 0.0027267293912687182
     x1744 c_e_x4825_ -1
     x1745 x4687 1.8423847238302142e-05
     x1745 c_e_x4825_ -1
     x1746 x4687 1.8423847238302142e-05
     x1746 c_e_x4825_ -1
     x1746 c_u_x5840_ -1
     x1747 x4687 -0.065798928026872303
     x1747 c_e_x4688_ 1
     x1747 c_u_x4694_ -1
     x1747 c_u_x4696_ -1
     x1747 c_u_x4698_ -1
     x1747 c_u_x4700_ -1
     x1747 c_u_x4702_ -1
     x1747 c_u_x4704_ -1
     x1747 c_u_x4706_ -1
     x1747 c_u_x4708_ -1
     x1747 c_u_x4710_ -1
     x1747 c_u_x4712_ -1
     x1747 c_u_x4829_ -1
     x1747 c_u_x4831_ -1
     x1747 c_u_x4833_ -1
     x1747 c_u_x4839_ -1
     x1747 c_u_x4841_ -1
     x1747 c_u_x4843_ -1
     x1747 c_u_x4845_ -1
     x1747 c_u_x4853_ -1
     x1747 c_u_x4855_ -1
     x1747 c_u_x4857_ -1
     x1747 c_u_x4859_ -1
     x1747 c_u_x4861_ -1
     x1747 c_u_x4871_ -1
     x1747 c_u_x4873_ -1
     x1747 c_u_x4875_ -1
     x1747 c_u_x4877_ -1
     x1747 c_u_x4879_ -1
     x1747 c_u_x4899_ -1
     x1747 c_u_x4901_ -1
     x1747 c_u_x4903_ -1
     x1747 c_u_x4905_ -1
     x1747 c_u_x4907_ -1
     x1747 c_u_x4927_ -1
     x1747 c_u_x4929_ -1
     x1747 c_u_x4931_ -1
     x1747 c_u_x4933_ -1
     x1747 c_u_x4935_ -1
     x1747 c_u_x4957_ -1
     x1747 c_u_x4959_ -1
     x1747 c_u_x4961_ -1
     x1747 c_u_x4963_ -1
     x1747 c_u_x4965_ -1
     x1747 c_u_x4967_ -1
     x1747 c_u_x4989_ -1
     x1747 c_u_x4991_ -1
     x1747 c_u_x4993_ -1
     x1747 c_u_x4995_ -1
     x1747 c_u_x4997_ -1
     x1747 c_u_x4999_ -1
     x1747 c_u_x5023_ -1
     x1747 c_u_x5025_ -1
     x1747 c_u_x5027_ -1
     x1747 c_u_x5029_ -1
     x1747 c_u_x5441_ -1
     x1747 c_u_x5447_ -1
     x1747 c_u_x5452_ -1
     x1747 c_u_x5462_ -1
     x1747 c_u_x5465_ -1
     x1747 c_u_x5467_ -1
     x1747 c_u_x5474_ -1
     x1747 c_u_x5482_ -1
     x1747 c_u_x5487_ -1
     x1747 c_u_x5491_ -1
     x1747 c_u_x5496_ -1
     x1747 c_u_x5502_ -1
     x1747 c_u_x5508_ -1
     x1747 c_u_x5511_ -1
     x1747 c_u_x5533_ -1
     x1747 c_u_x5541_ -1
     x1747 c_u_x5549_ -1
     x1747 c_u_x5551_ -1
     x1747 c_u_x5563_ -1
     x1747 c_u_x5567_ -1
     x1747 c_u_x5570_ -1
     x1747 c_u_x5572_ -1
     x1747 c_u_x5576_ -1
     x1747 c_u_x5582_ -1
     x1747 c_u_x5584_ -1
     x1747 c_u_x5586_ -1
     x1747 c_u_x5590_ -1
     x1747 c_u_x5592_ -1
     x1747 c_u_x5596_ -1
     x1747 c_u_x5601_ -1
     x1747 c_u_x5604_ -1
     x1747 c_u_x5609_ -1
     x1747 c_u_x5614_ -1
     x1747 c_u_x5627_ -1
     x1747 c_u_x5638_ -1
     x1747 c_u_x5642_ -1
     x1747 c_u_x5646_ -1
     x1747 c_u_x5650_ -1
     x1747 c_u_x5655_ -1
     x1747 c_u_x5661_ -1
     x1747 c_u_x5664_ -1
     x1747 c_u_x5679_ -1
     x1747 c_u_x5681_ -1
     x1747 c_u_x5683_ -1
     x1747 c_u_x5685_ -1
     x1747 c_u_x5687_ -1
     x1747 c_u_x5692_ -1
     x1747 c_u_x5699_ -1
     x1747 c_u_x5702_ -1
     x1747 c_u_x5704_ -1
     x1747 c_u_x5722_ -1
     x1747 c_u_x5724_ -1
     x1747 c_u_x5726_ -1
     x1747 c_u_x5728_ -1
     x1747 c_u_x5735_ -1
     x1747 c_u_x5744_ -1
     x1747 c_u_x5753_ -1
     x1747 c_u_x5763_ -1
     x1747 c_u_x5766_ -1
     x1747 c_u_x5774_ -1
     x1747 c_u_x5781_ -1
     x1747 c_u_x5784_ -1
     x1747 c_u_x5786_ -1
     x1747 c_u_x5789_ -1
     x1747 c_u_x5791_ -1
     x1747 c_u_x5800_ -1
     x1747 c_u_x5805_ -1
     x1747 c_u_x5810_ -1
     x1747 c_u_x5823_ -1
     x1747 c_u_x5830_ -1
     x1747 c_u_x5832_ -1
     x1748 x4687 -0.065798928026872316
     x1748 c_e_x4688_ 1
     x1748 c_u_x4694_ -1
     x1748 c_u_x4696_ -1
     x1748 c_u_x4698_ -1
     x1748 c_u_x4700_ -1
     x1748 c_u_x4702_ -1
     x1748 c_u_x4704_ -1
     x1748 c_u_x4706_ -1
     x1748 c_u_x4714_ -1
     x1748 c_u_x4716_ -1
     x1748 c_u_x4718_ -1
     x1748 c_u_x4855_ -1
     x1748 c_u_x4857_ -1
     x1748 c_u_x4859_ -1
     x1748 c_u_x4869_ -1
     x1748 c_u_x4871_ -1
     x1748 c_u_x4873_ -1
     x1748 c_u_x4875_ -1
     x1748 c_u_x4877_ -1
     x1748 c_u_x4879_ -1
     x1748 c_u_x4895_ -1
     x1748 c_u_x4897_ -1
     x1748 c_u_x4899_ -1
     x1748 c_u_x4901_ -1
     x1748 c_u_x4903_ -1
     x1748 c_u_x4905_ -1
     x1748 c_u_x4907_ -1
     x1748 c_u_x4923_ -1
     x1748 c_u_x4925_ -1
     x1748 c_u_x4927_ -1
     x1748 c_u_x4929_ -1
     x1748 c_u_x4931_ -1
     x1748 c_u_x4933_ -1
     x1748 c_u_x4935_ -1
     x1748 c_u_x4953_ -1
     x1748 c_u_x4955_ -1
     x1748 c_u_x4957_ -1
     x1748 c_u_x4959_ -1
     x1748 c_u_x4961_ -1
     x1748 c_u_x4963_ -1
     x1748 c_u_x4965_ -1
     x1748 c_u_x4967_ -1
     x1748 c_u_x4983_ -1
     x1748 c_u_x4985_ -1
     x1748 c_u_x4987_ -1
     x1748 c_u_x4989_ -1
     x1748 c_u_x4991_ -1
     x1748 c_u_x4993_ -1
     x1748 c_u_x4995_ -1
     x1748 c_u_x4997_ -1
     x1748 c_u_x4999_ -1
     x1748 c_u_x5015_ -1
     x1748 c_u_x5017_ -1
     x1748 c_u_x5019_ -1
     x1748 c_u_x5023_ -1
     x1748 c_u_x5025_ -1
     x1748 c_u_x5027_ -1
     x1748 c_u_x5029_ -1
     x1748 c_u_x5441_ -1
     x1748 c_u_x5447_ -1
     x1748 c_u_x5452_ -1
     x1748 c_u_x5462_ -1
     x1748 c_u_x5465_ -1
     x1748 c_u_x5467_ -1
     x1748 c_u_x5474_ -1
     x1748 c_u_x5482_ -1
     x1748 c_u_x5487_ -1
     x1748 c_u_x5491_ -1
     x1748 c_u_x5496_ -1
     x1748 c_u_x5500_ -1
     x1748 c_u_x5502_ -1
     x1748 c_u_x5508_ -1
     x1748 c_u_x5511_ -1
     x1748 c_u_x5533_ -1
     x1748 c_u_x5541_ -1
     x1748 c_u_x5549_ -1
     x1748 c_u_x5551_ -1
     x1748 c_u_x5558_ -1
     x1748 c_u_x5560_ -1
     x1748 c_u_x5563_ -1
     x1748 c_u_x5567_ -1
     x1748 c_u_x5570_ -1
     x1748 c_u_x5572_ -1
     x1748 c_u_x5576_ -1
     x1748 c_u_x5582_ -1
     x1748 c_u_x5584_ -1
     x1748 c_u_x5586_ -1
     x1748 c_u_x5588_ -1
     x1748 c_u_x5590_ -1
     x1748 c_u_x5592_ -1
     x1748 c_u_x5596_ -1
     x1748 c_u_x5601_ -1
     x1748 c_u_x5604_ -1
     x1748 c_u_x5609_ -1
     x1748 c_u_x5618_ -1
     x1748 c_u_x5627_ -1
     x1748 c_u_x5638_ -1
     x1748 c_u_x5642_ -1
     x1748 c_u_x5646_ -1
     x1748 c_u_x5650_ -1
     x1748 c_u_x5655_ -1
     x1748 c_u_x5661_ -1
     x1748 c_u_x5664_ -1
     x1748 c_u_x5679_ -1
     x1748 c_u_x5681_ -1
     x1748 c_u_x5683_ -1
     x1748 c_u_x5685_ -1
     x1748 c_u_x5687_ -1
     x1748 c_u_x5692_ -1
     x1748 c_u_x5694_ -1
     x1748 c_u_x5702_ -1
     x1748 c_u_x5704_ -1
     x1748 c_u_x5722_ -1
     x1748 c_u_x5724_ -1
     x1748 c_u_x5726_ -1
     x1748 c_u_x5728_ -1
     x1748 c_u_x5735_ -1
     x1748 c_u_x5740_ -1
     x1748 c_u_x5744_ -1
     x1748 c_u_x5753_ -1
     x1748 c_u_x5763_ -1
     x1748 c_u_x5766_ -1
     x1748 c_u_x5772_ -1
     x1748 c_u_x5774_ -1
     x1748 c_u_x5781_ -1
     x1748 c_u_x5784_ -1
     x1748 c_u_x5786_ -1
     x1748 c_u_x5789_ -1
     x1748 c_u_x5791_ -1
     x1748 c_u_x5800_ -1
     x1748 c_u_x5805_ -1
     x1748 c_u_x5823_ -1
     x1748 c_u_x5830_ -1
     x1749 x4687 -0.065798928026872316
     x1749 c_e_x4688_ 1
     x1749 c_u_x4694_ -1
     x1749 c_u_x4696_ -1
     x1749 c_u_x4698_ -1
     x1749 c_u_x4720_ -1
     x1749 c_u_x4722_ -1
     x1749 c_u_x4724_ -1
     x1749 c_u_x4726_ -1
     x1749 c_u_x4728_ -1
     x1749 c_u_x4730_ -1
     x1749 c_u_x4732_ -1
     x1749 c_u_x4905_ -1
     x1749 c_u_x4907_ -1
     x1749 c_u_x4933_ -1
     x1749 c_u_x4935_ -1
     x1749 c_u_x4961_ -1
     x1749 c_u_x4963_ -1
     x1749 c_u_x4965_ -1
     x1749 c_u_x4967_ -1
     x1749 c_u_x4991_ -1
     x1749 c_u_x4993_ -1
     x1749 c_u_x4995_ -1
     x1749 c_u_x4997_ -1
     x1749 c_u_x4999_ -1
     x1749 c_u_x5021_ -1
     x1749 c_u_x5023_ -1
     x1749 c_u_x5025_ -1
     x1749 c_u_x5027_ -1
     x1749 c_u_x5029_ -1
     x1749 c_u_x5031_ -1
     x1749 c_u_x5045_ -1
     x1749 c_u_x5047_ -1
     x1749 c_u_x5049_ -1
     x1749 c_u_x5051_ -1
     x1749 c_u_x5053_ -1
     x1749 c_u_x5055_ -1
     x1749 c_u_x5057_ -1
     x1749 c_u_x5075_ -1
     x1749 c_u_x5077_ -1
     x1749 c_u_x5079_ -1
     x1749 c_u_x5081_ -1
     x1749 c_u_x5083_ -1
     x1749 c_u_x5085_ -1
     x1749 c_u_x5087_ -1
     x1749 c_u_x5107_ -1
     x1749 c_u_x5109_ -1
     x1749 c_u_x5111_ -1
     x1749 c_u_x5113_ -1
     x1749 c_u_x5115_ -1
     x1749 c_u_x5117_ -1
     x1749 c_u_x5143_ -1
     x1749 c_u_x5145_ -1
     x1749 c_u_x5147_ -1
     x1749 c_u_x5149_ -1
     x1749 c_u_x5151_ -1
     x1749 c_u_x5183_ -1
     x1749 c_u_x5444_ -1
     x1749 c_u_x5452_ -1
     x1749 c_u_x5454_ -1
     x1749 c_u_x5462_ -1
     x1749 c_u_x5467_ -1
     x1749 c_u_x5474_ -1
     x1749 c_u_x5485_ -1
     x1749 c_u_x5491_ -1
     x1749 c_u_x5493_ -1
     x1749 c_u_x5496_ -1
     x1749 c_u_x5500_ -1
     x1749 c_u_x5502_ -1
     x1749 c_u_x5506_ -1
     x1749 c_u_x5511_ -1
     x1749 c_u_x5516_ -1
     x1749 c_u_x5518_ -1
     x1749 c_u_x5531_ -1
     x1749 c_u_x5533_ -1
     x1749 c_u_x5541_ -1
     x1749 c_u_x5545_ -1
     x1749 c_u_x5549_ -1
     x1749 c_u_x5551_ -1
     x1749 c_u_x5563_ -1
     x1749 c_u_x5567_ -1
     x1749 c_u_x5570_ -1
     x1749 c_u_x5572_ -1
     x1749 c_u_x5574_ -1
     x1749 c_u_x5576_ -1
     x1749 c_u_x5582_ -1
     x1749 c_u_x5584_ -1
     x1749 c_u_x5586_ -1
     x1749 c_u_x5592_ -1
     x1749 c_u_x5596_ -1
     x1749 c_u_x5604_ -1
     x1749 c_u_x5606_ -1
     x1749 c_u_x5611_ -1
     x1749 c_u_x5634_ -1
     x1749 c_u_x5640_ -1
     x1749 c_u_x5642_ -1
     x1749 c_u_x5650_ -1
     x1749 c_u_x5653_ -1
     x1749 c_u_x5655_ -1
     x1749 c_u_x5675_ -1
     x1749 c_u_x5681_ -1
     x1749 c_u_x5683_ -1
     x1749 c_u_x5685_ -1
     x1749 c_u_x5687_ -1
     x1749 c_u_x5694_ -1
     x1749 c_u_x5697_ -1
     x1749 c_u_x5706_ -1
     x1749 c_u_x5713_ -1
     x1749 c_u_x5715_ -1
     x1749 c_u_x5726_ -1
     x1749 c_u_x5733_ -1
     x1749 c_u_x5735_ -1
     x1749 c_u_x5742_ -1
     x1749 c_u_x5748_ -1
     x1749 c_u_x5753_ -1
     x1749 c_u_x5755_ -1
     x1749 c_u_x5757_ -1
     x1749 c_u_x5766_ -1
     x1749 c_u_x5781_ -1
     x1749 c_u_x5784_ -1
     x1749 c_u_x5786_ -1
     x1749 c_u_x5789_ -1
     x1749 c_u_x5791_ -1
     x1749 c_u_x5796_ -1
     x1749 c_u_x5800_ -1
     x1749 c_u_x5805_ -1
     x1749 c_u_x5812_ -1
     x1749 c_u_x5826_ -1
     x1749 c_u_x5830_ -1
     x1750 x4687 -0.065798928026872316
     x1750 c_e_x4688_ 1
     x1750 c_u_x4694_ -1
     x1750 c_u_x4696_ -1
     x1750 c_u_x4698_ -1
     x1750 c_u_x4720_ -1
     x1750 c_u_x4722_ -1
     x1750 c_u_x4724_ -1
     x1750 c_u_x4726_ -1
     x1750 c_u_x4734_ -1
     x1750 c_u_x4736_ -1
     x1750 c_u_x4738_ -1
     x1750 c_u_x4905_ -1
     x1750 c_u_x4907_ -1
     x1750 c_u_x4933_ -1
     x1750 c_u_x4935_ -1
     x1750 c_u_x4961_ -1
     x1750 c_u_x4963_ -1
     x1750 c_u_x4965_ -1
     x1750 c_u_x4967_ -1
     x1750 c_u_x4991_ -1
     x1750 c_u_x4993_ -1
     x1750 c_u_x4995_ -1
     x1750 c_u_x4997_ -1
     x1750 c_u_x4999_ -1
     x1750 c_u_x5021_ -1
     x1750 c_u_x5023_ -1
     x1750 c_u_x5025_ -1
     x1750 c_u_x5027_ -1
     x1750 c_u_x5029_ -1
     x1750 c_u_x5031_ -1
     x1750 c_u_x5033_ -1
     x1750 c_u_x5047_ -1
     x1750 c_u_x5049_ -1
     x1750 c_u_x5051_ -1
     x1750 c_u_x5053_ -1
     x1750 c_u_x5055_ -1
     x1750 c_u_x5057_ -1
     x1750 c_u_x5059_ -1
     x1750 c_u_x5061_ -1
     x1750 c_u_x5079_ -1
     x1750 c_u_x5081_ -1
     x1750 c_u_x5083_ -1
     x1750 c_u_x5085_ -1
     x1750 c_u_x5087_ -1
     x1750 c_u_x5089_ -1
     x1750 c_u_x5091_ -1
     x1750 c_u_x5093_ -1
     x1750 c_u_x5111_ -1
     x1750 c_u_x5113_ -1
     x1750 c_u_x5115_ -1
     x1750 c_u_x5117_ -1
     x1750 c_u_x5119_ -1
     x1750 c_u_x5121_ -1
     x1750 c_u_x5123_ -1
     x1750 c_u_x5125_ -1
     x1750 c_u_x5149_ -1
     x1750 c_u_x5151_ -1
     x1750 c_u_x5153_ -1
     x1750 c_u_x5155_ -1
     x1750 c_u_x5157_ -1
     x1750 c_u_x5159_ -1
     x1750 c_u_x5185_ -1
     x1750 c_u_x5187_ -1
     x1750 c_u_x5189_ -1
     x1750 c_u_x5191_ -1
     x1750 c_u_x5439_ -1
     x1750 c_u_x5452_ -1
     x1750 c_u_x5454_ -1
     x1750 c_u_x5459_ -1
     x1750 c_u_x5462_ -1
     x1750 c_u_x5467_ -1
     x1750 c_u_x5474_ -1
     x1750 c_u_x5485_ -1
     x1750 c_u_x5491_ -1
     x1750 c_u_x5493_ -1
     x1750 c_u_x5496_ -1
     x1750 c_u_x5500_ -1
     x1750 c_u_x5502_ -1
     x1750 c_u_x5504_ -1
     x1750 c_u_x5506_ -1
     x1750 c_u_x5511_ -1
     x1750 c_u_x5513_ -1
     x1750 c_u_x5516_ -1
     x1750 c_u_x5518_ -1
     x1750 c_u_x5523_ -1
     x1750 c_u_x5531_ -1
     x1750 c_u_x5533_ -1
     x1750 c_u_x5535_ -1
     x1750 c_u_x5537_ -1
     x1750 c_u_x5539_ -1
     x1750 c_u_x5541_ -1
     x1750 c_u_x5545_ -1
     x1750 c_u_x5549_ -1
     x1750 c_u_x5551_ -1
     x1750 c_u_x5554_ -1
     x1750 c_u_x5563_ -1
     x1750 c_u_x5567_ -1
     x1750 c_u_x5570_ -1
     x1750 c_u_x5572_ -1
     x1750 c_u_x5574_ -1
     x1750 c_u_x5576_ -1
     x1750 c_u_x5582_ -1
     x1750 c_u_x5584_ -1
     x1750 c_u_x5586_ -1
     x1750 c_u_x5592_ -1
     x1750 c_u_x5596_ -1
     x1750 c_u_x5604_ -1
     x1750 c_u_x5606_ -1
     x1750 c_u_x5611_ -1
     x1750 c_u_x5616_ -1
     x1750 c_u_x5624_ -1
     x1750 c_u_x5634_ -1
     x1750 c_u_x5636_ -1
     x1750 c_u_x5640_ -1
     x1750 c_u_x5642_ -1
     x1750 c_u_x5644_ -1
     x1750 c_u_x5650_ -1
     x1750 c_u_x5655_ -1
     x1750 c_u_x5669_ -1
     x1750 c_u_x5675_ -1
     x1750 c_u_x5681_ -1
     x1750 c_u_x5683_ -1
     x1750 c_u_x5685_ -1
     x1750 c_u_x5687_ -1
     x1750 c_u_x5697_ -1
     x1750 c_u_x5706_ -1
     x1750 c_u_x5708_ -1
     x1750 c_u_x5713_ -1
     x1750 c_u_x5715_ -1
     x1750 c_u_x5726_ -1
     x1750 c_u_x5733_ -1
     x1750 c_u_x5735_ -1
     x1750 c_u_x5737_ -1
     x1750 c_u_x5746_ -1
     x1750 c_u_x5748_ -1
     x1750 c_u_x5753_ -1
     x1750 c_u_x5755_ -1
     x1750 c_u_x5757_ -1
     x1750 c_u_x5766_ -1
     x1750 c_u_x5777_ -1
     x1750 c_u_x5781_ -1
     x1750 c_u_x5784_ -1
     x1750 c_u_x5786_ -1
     x1750 c_u_x5789_ -1
     x1750 c_u_x5791_ -1
     x1750 c_u_x5796_ -1
     x1750 c_u_x5800_ -1
     x1750 c_u_x5805_ -1
     x1750 c_u_x5821_ -1
     x1750 c_u_x5826_ -1
     x1750 c_u_x5830_ -1
     x1751 x4687 -0.065798928026872316
     x1751 c_e_x4688_ 1
     x1751 c_u_x4740_ -1
     x1751 c_u_x4742_ -1
     x1751 c_u_x4744_ -1
     x1751 c_u_x4746_ -1
     x1751 c_u_x4748_ -1
     x1751 c_u_x4750_ -1
     x1751 c_u_x4752_ -1
     x1751 c_u_x4754_ -1
     x1751 c_u_x4756_ -1
     x1751 c_u_x4758_ -1
     x1751 c_u_x4887_ -1
     x1751 c_u_x4889_ -1
     x1751 c_u_x4891_ -1
     x1751 c_u_x4893_ -1
     x1751 c_u_x4915_ -1
     x1751 c_u_x4917_ -1
     x1751 c_u_x4919_ -1
     x1751 c_u_x4921_ -1
     x1751 c_u_x4943_ -1
     x1751 c_u_x4945_ -1
     x1751 c_u_x4947_ -1
     x1751 c_u_x4949_ -1
     x1751 c_u_x4951_ -1
     x1751 c_u_x4973_ -1
     x1751 c_u_x4975_ -1
     x1751 c_u_x4977_ -1
     x1751 c_u_x4979_ -1
     x1751 c_u_x4981_ -1
     x1751 c_u_x5003_ -1
     x1751 c_u_x5005_ -1
     x1751 c_u_x5007_ -1
     x1751 c_u_x5009_ -1
     x1751 c_u_x5011_ -1
     x1751 c_u_x5013_ -1
     x1751 c_u_x5035_ -1
     x1751 c_u_x5037_ -1
     x1751 c_u_x5039_ -1
     x1751 c_u_x5041_ -1
     x1751 c_u_x5457_ -1
     x1751 c_u_x5470_ -1
     x1751 c_u_x5479_ -1
     x1751 c_u_x5489_ -1
     x1751 c_u_x5504_ -1
     x1751 c_u_x5527_ -1
     x1751 c_u_x5529_ -1
     x1751 c_u_x5547_ -1
     x1751 c_u_x5565_ -1
     x1751 c_u_x5579_ -1
     x1751 c_u_x5616_ -1
     x1751 c_u_x5621_ -1
     x1751 c_u_x5630_ -1
     x1751 c_u_x5658_ -1
     x1751 c_u_x5671_ -1
     x1751 c_u_x5677_ -1
     x1751 c_u_x5690_ -1
     x1751 c_u_x5708_ -1
     x1751 c_u_x5711_ -1
     x1751 c_u_x5720_ -1
     x1751 c_u_x5759_ -1
     x1751 c_u_x5768_ -1
     x1751 c_u_x5779_ -1
     x1751 c_u_x5793_ -1
     x1751 c_u_x5807_ -1
     x1751 c_u_x5834_ -1
     x1752 x4687 -0.065798928026872316
     x1752 c_e_x4688_ 1
     x1752 c_u_x4740_ -1
     x1752 c_u_x4742_ -1
     x1752 c_u_x4744_ -1
     x1752 c_u_x4760_ -1
     x1752 c_u_x4762_ -1
     x1752 c_u_x4764_ -1
     x1752 c_u_x4766_ -1
     x1752 c_u_x4768_ -1
     x1752 c_u_x4770_ -1
     x1752 c_u_x4772_ -1
     x1752 c_u_x4915_ -1
     x1752 c_u_x4917_ -1
     x1752 c_u_x4943_ -1
     x1752 c_u_x4945_ -1
     x1752 c_u_x4973_ -1
     x1752 c_u_x4975_ -1
     x1752 c_u_x4977_ -1
     x1752 c_u_x4979_ -1
     x1752 c_u_x5003_ -1
     x1752 c_u_x5005_ -1
     x1752 c_u_x5007_ -1
     x1752 c_u_x5009_ -1
     x1752 c_u_x5011_ -1
     x1752 c_u_x5031_ -1
     x1752 c_u_x5033_ -1
     x1752 c_u_x5035_ -1
     x1752 c_u_x5037_ -1
     x1752 c_u_x5039_ -1
     x1752 c_u_x5041_ -1
     x1752 c_u_x5043_ -1
     x1752 c_u_x5055_ -1
     x1752 c_u_x5057_ -1
     x1752 c_u_x5059_ -1
     x1752 c_u_x5061_ -1
     x1752 c_u_x5063_ -1
     x1752 c_u_x5065_ -1
     x1752 c_u_x5067_ -1
     x1752 c_u_x5069_ -1
     x1752 c_u_x5083_ -1
     x1752 c_u_x5085_ -1
     x1752 c_u_x5087_ -1
     x1752 c_u_x5089_ -1
     x1752 c_u_x5091_ -1
     x1752 c_u_x5093_ -1
     x1752 c_u_x5095_ -1
     x1752 c_u_x5097_ -1
     x1752 c_u_x5115_ -1
     x1752 c_u_x5117_ -1
     x1752 c_u_x5119_ -1
     x1752 c_u_x5121_ -1
     x1752 c_u_x5123_ -1
     x1752 c_u_x5125_ -1
     x1752 c_u_x5127_ -1
     x1752 c_u_x5129_ -1
     x1752 c_u_x5153_ -1
     x1752 c_u_x5155_ -1
     x1752 c_u_x5157_ -1
     x1752 c_u_x5159_ -1
     x1752 c_u_x5161_ -1
     x1752 c_u_x5163_ -1
     x1752 c_u_x5185_ -1
     x1752 c_u_x5187_ -1
     x1752 c_u_x5189_ -1
     x1752 c_u_x5191_ -1
     x1752 c_u_x5439_ -1
     x1752 c_u_x5459_ -1
     x1752 c_u_x5489_ -1
     x1752 c_u_x5493_ -1
     x1752 c_u_x5504_ -1
     x1752 c_u_x5506_ -1
     x1752 c_u_x5513_ -1
     x1752 c_u_x5516_ -1
     x1752 c_u_x5518_ -1
     x1752 c_u_x5523_ -1
     x1752 c_u_x5525_ -1
     x1752 c_u_x5527_ -1
     x1752 c_u_x5529_ -1
     x1752 c_u_x5531_ -1
     x1752 c_u_x5535_ -1
     x1752 c_u_x5537_ -1
     x1752 c_u_x5539_ -1
     x1752 c_u_x5547_ -1
     x1752 c_u_x5554_ -1
     x1752 c_u_x5556_ -1
     x1752 c_u_x5574_ -1
     x1752 c_u_x5579_ -1
     x1752 c_u_x5606_ -1
     x1752 c_u_x5616_ -1
     x1752 c_u_x5621_ -1
     x1752 c_u_x5624_ -1
     x1752 c_u_x5630_ -1
     x1752 c_u_x5636_ -1
     x1752 c_u_x5640_ -1
     x1752 c_u_x5644_ -1
     x1752 c_u_x5658_ -1
     x1752 c_u_x5669_ -1
     x1752 c_u_x5671_ -1
     x1752 c_u_x5673_ -1
     x1752 c_u_x5675_ -1
     x1752 c_u_x5677_ -1
     x1752 c_u_x5706_ -1
     x1752 c_u_x5708_ -1
     x1752 c_u_x5711_ -1
     x1752 c_u_x5720_ -1
     x1752 c_u_x5737_ -1
     x1752 c_u_x5746_ -1
     x1752 c_u_x5750_ -1
     x1752 c_u_x5753_ -1
     x1752 c_u_x5755_ -1
     x1752 c_u_x5757_ -1
     x1752 c_u_x5759_ -1
     x1752 c_u_x5770_ -1
     x1752 c_u_x5777_ -1
     x1752 c_u_x5779_ -1
     x1752 c_u_x5791_ -1
     x1752 c_u_x5793_ -1
     x1752 c_u_x5807_ -1
     x1752 c_u_x5816_ -1
     x1752 c_u_x5821_ -1
     x1753 x4687 -0.18952132922924378
     x1753 c_e_x4688_ 1
     x1753 c_u_x4740_ -1
     x1753 c_u_x4742_ -1
     x1753 c_u_x4744_ -1
     x1753 c_u_x4760_ -1
     x1753 c_u_x4762_ -1
     x1753 c_u_x4764_ -1
     x1753 c_u_x4766_ -1
     x1753 c_u_x4774_ -1
     x1753 c_u_x4776_ -1
     x1753 c_u_x4778_ -1
     x1753 c_u_x4780_ -1
     x1753 c_u_x4782_ -1
     x1753 c_u_x4784_ -1
     x1753 c_u_x4786_ -1
     x1753 c_u_x4788_ -1
     x1753 c_u_x4790_ -1
     x1753 c_u_x4792_ -1
     x1753 c_u_x4794_ -1
     x1753 c_u_x4796_ -1
     x1753 c_u_x4798_ -1
     x1753 c_u_x4800_ -1
     x1753 c_u_x4802_ -1
     x1753 c_u_x4804_ -1
     x1753 c_u_x4806_ -1
     x1753 c_u_x4808_ -1
     x1753 c_u_x4810_ -1
     x1753 c_u_x4812_ -1
     x1753 c_u_x4814_ -1
     x1753 c_u_x4816_ -1
     x1753 c_u_x4818_ -1
     x1753 c_u_x4820_ -1
     x1753 c_u_x4822_ -1
     x1753 c_u_x4824_ -1
     x1753 c_u_x4826_ -1
     x1753 c_u_x4915_ -1
     x1753 c_u_x4917_ -1
     x1753 c_u_x4943_ -1
     x1753 c_u_x4945_ -1
     x1753 c_u_x4973_ -1
     x1753 c_u_x4975_ -1
     x1753 c_u_x4977_ -1
     x1753 c_u_x4979_ -1
     x1753 c_u_x5003_ -1
     x1753 c_u_x5005_ -1
     x1753 c_u_x5007_ -1
     x1753 c_u_x5009_ -1
     x1753 c_u_x5011_ -1
     x1753 c_u_x5033_ -1
     x1753 c_u_x5035_ -1
     x1753 c_u_x5037_ -1
     x1753 c_u_x5039_ -1
     x1753 c_u_x5041_ -1
     x1753 c_u_x5043_ -1
     x1753 c_u_x5059_ -1
     x1753 c_u_x5061_ -1
     x1753 c_u_x5063_ -1
     x1753 c_u_x5065_ -1
     x1753 c_u_x5067_ -1
     x1753 c_u_x5069_ -1
     x1753 c_u_x5071_ -1
     x1753 c_u_x5073_ -1
     x1753 c_u_x5089_ -1
     x1753 c_u_x5091_ -1
     x1753 c_u_x5093_ -1
     x1753 c_u_x5095_ -1
     x1753 c_u_x5097_ -1
     x1753 c_u_x5099_ -1
     x1753 c_u_x5101_ -1
     x1753 c_u_x5103_ -1
     x1753 c_u_x5105_ -1
     x1753 c_u_x5123_ -1
     x1753 c_u_x5125_ -1
     x1753 c_u_x5127_ -1
     x1753 c_u_x5129_ -1
     x1753 c_u_x5131_ -1
     x1753 c_u_x5133_ -1
     x1753 c_u_x5135_ -1
     x1753 c_u_x5137_ -1
     x1753 c_u_x5139_ -1
     x1753 c_u_x5141_ -1
     x1753 c_u_x5161_ -1
     x1753 c_u_x5163_ -1
     x1753 c_u_x5165_ -1
     x1753 c_u_x5167_ -1
     x1753 c_u_x5169_ -1
     x1753 c_u_x5171_ -1
     x1753 c_u_x5173_ -1
     x1753 c_u_x5175_ -1
     x1753 c_u_x5177_ -1
     x1753 c_u_x5179_ -1
     x1753 c_u_x5181_ -1
     x1753 c_u_x5193_ -1
     x1753 c_u_x5195_ -1
     x1753 c_u_x5197_ -1
     x1753 c_u_x5199_ -1
     x1753 c_u_x5201_ -1
     x1753 c_u_x5203_ -1
     x1753 c_u_x5205_ -1
     x1753 c_u_x5207_ -1
     x1753 c_u_x5209_ -1
     x1753 c_u_x5211_ -1
     x1753 c_u_x5213_ -1
     x1753 c_u_x5215_ -1
     x1753 c_u_x5217_ -1
     x1753 c_u_x5219_ -1
     x1753 c_u_x5221_ -1
     x1753 c_u_x5223_ -1
     x1753 c_u_x5225_ -1
     x1753 c_u_x5227_ -1
     x1753 c_u_x5229_ -1
     x1753 c_u_x5231_ -1
     x1753 c_u_x5233_ -1
     x1753 c_u_x5235_ -1
     x1753 c_u_x5237_ -1
     x1753 c_u_x5239_ -1
     x1753 c_u_x5241_ -1
     x1753 c_u_x5243_ -1
     x1753 c_u_x5245_ -1
     x1753 c_u_x5247_ -1
     x1753 c_u_x5249_ -1
     x1753 c_u_x5251_ -1
     x1753 c_u_x5253_ -1
     x1753 c_u_x5255_ -1
     x1753 c_u_x5257_ -1
     x1753 c_u_x5259_ -1
     x1753 c_u_x5261_ -1
     x1753 c_u_x5263_ -1
     x1753 c_u_x5265_ -1
     x1753 c_u_x5267_ -1
     x1753 c_u_x5269_ -1
     x1753 c_u_x5271_ -1
     x1753 c_u_x5273_ -1
     x1753 c_u_x5275_ -1
     x1753 c_u_x5277_ -1
     x1753 c_u_x5279_ -1
     x1753 c_u_x5281_ -1
     x1753 c_u_x5283_ -1
     x1753 c_u_x5285_ -1
     x1753 c_u_x5287_ -1
     x1753 c_u_x5289_ -1
     x1753 c_u_x5291_ -1
     x1753 c_u_x5293_ -1
     x1753 c_u_x5295_ -1
     x1753 c_u_x5297_ -1
     x1753 c_u_x5299_ -1
     x1753 c_u_x5301_ -1
     x1753 c_u_x5303_ -1
     x1753 c_u_x5305_ -1
     x1753 c_u_x5307_ -1
     x1753 c_u_x5309_ -1
     x1753 c_u_x5311_ -1
     x1753 c_u_x5313_ -1
     x1753 c_u_x5315_ -1
     x1753 c_u_x5317_ -1
     x1753 c_u_x5319_ -1
     x1753 c_u_x5321_ -1
     x1753 c_u_x5323_ -1
     x1753 c_u_x5325_ -1
     x1753 c_u_x5327_ -1
     x1753 c_u_x5329_ -1
     x1753 c_u_x5331_ -1
     x1753 c_u_x5333_ -1
     x1753 c_u_x5335_ -1
     x1753 c_u_x5337_ -1
     x1753 c_u_x5339_ -1
     x1753 c_u_x5341_ -1
     x1753 c_u_x5343_ -1
     x1753 c_u_x5345_ -1
     x1753 c_u_x5347_ -1
     x1753 c_u_x5349_ -1
     x1753 c_u_x5351_ -1
     x1753 c_u_x5353_ -1
     x1753 c_u_x5355_ -1
     x1753 c_u_x5357_ -1
     x1753 c_u_x5359_ -1
     x1753 c_u_x5361_ -1
     x1753 c_u_x5363_ -1
     x1753 c_u_x5365_ -1
     x1753 c_u_x5367_ -1
     x1753 c_u_x5369_ -1
     x1753 c_u_x5371_ -1
     x1753 c_u_x5373_ -1
     x1753 c_u_x5375_ -1
     x1753 c_u_x5377_ -1
     x1753 c_u_x5379_ -1
     x1753 c_u_x5381_ -1
     x1753 c_u_x5383_ -1
     x1753 c_u_x5385_ -1
     x1753 c_u_x5387_ -1
     x1753 c_u_x5389_ -1
     x1753 c_u_x5391_ -1
     x1753 c_u_x5393_ -1
     x1753 c_u_x5395_ -1
     x1753 c_u_x5397_ -1
     x1753 c_u_x5399_ -1
     x1753 c_u_x5401_ -1
     x1753 c_u_x5403_ -1
     x1753 c_u_x5405_ -1
     x1753 c_u_x5407_ -1
     x1753 c_u_x5409_ -1
     x1753 c_u_x5411_ -1
     x1753 c_u_x5413_ -1
     x1753 c_u_x5415_ -1
     x1753 c_u_x5417_ -1
     x1753 c_u_x5419_ -1
     x1753 c_u_x5421_ -1
     x1753 c_u_x5423_ -1
     x1753 c_u_x5425_ -1
     x1753 c_u_x5427_ -1
     x1753 c_u_x5429_ -1
     x1753 c_u_x5431_ -1
     x1753 c_u_x5433_ -1
     x1753 c_u_x5435_ -1
     x1753 c_u_x5439_ -1
     x1753 c_u_x5476_ -1
     x1753 c_u_x5489_ -1
     x1753 c_u_x5504_ -1
     x1753 c_u_x5523_ -1
     x1753 c_u_x5525_ -1
     x1753 c_u_x5527_ -1
     x1753 c_u_x5529_ -1
     x1753 c_u_x5537_ -1
     x1753 c_u_x5539_ -1
     x1753 c_u_x5547_ -1
     x1753 c_u_x5556_ -1
     x1753 c_u_x5579_ -1
     x1753 c_u_x5616_ -1
     x1753 c_u_x5621_ -1
     x1753 c_u_x5624_ -1
     x1753 c_u_x5630_ -1
     x1753 c_u_x5636_ -1
     x1753 c_u_x5644_ -1
     x1753 c_u_x5658_ -1
     x1753 c_u_x5669_ -1
     x1753 c_u_x5671_ -1
     x1753 c_u_x5673_ -1
     x1753 c_u_x5675_ -1
     x1753 c_u_x5677_ -1
     x1753 c_u_x5708_ -1
     x1753 c_u_x5711_ -1
     x1753 c_u_x5720_ -1
     x1753 c_u_x5737_ -1
     x1753 c_u_x5746_ -1
     x1753 c_u_x5750_ -1
     x1753 c_u_x5755_ -1
     x1753 c_u_x5759_ -1
     x1753 c_u_x5770_ -1
     x1753 c_u_x5777_ -1
     x1753 c_u_x5779_ -1
     x1753 c_u_x5793_ -1
     x1753 c_u_x5803_ -1
     x1753 c_u_x5807_ -1
     x1753 c_u_x5816_ -1
     x1753 c_u_x5837_ -1
     x1753 c_u_x5839_ -1
     x1753 c_u_x5841_ -1
     x1753 c_u_x5843_ -1
     x1754 c_e_x4689_ 1
     x1755 c_e_x4690_ 1
     x1756 c_e_x4691_ 1
     x1757 c_e_x4692_ 1
     x1758 c_e_x4693_ 1
     x1758 c_u_x4694_ 1
     x1759 c_e_x4695_ 1
     x1759 c_u_x4696_ 1
     x1760 c_e_x4697_ 1
     x1760 c_u_x4698_ 1
     x1761 c_e_x4699_ 1
     x1761 c_u_x4700_ 1
     x1762 c_e_x4701_ 1
     x1762 c_u_x4702_ 1
     x1763 c_e_x4703_ 1
     x1763 c_u_x4704_ 1
     x1764 c_e_x4705_ 1
     x1764 c_u_x4706_ 1
     x1765 c_e_x4707_ 1
     x1765 c_u_x4708_ 1
     x1766 c_e_x4709_ 1
     x1766 c_u_x4710_ 1
     x1767 c_e_x4711_ 1
     x1767 c_u_x4712_ 1
     x1768 c_e_x4713_ 1
     x1768 c_u_x4714_ 1
     x1769 c_e_x4715_ 1
     x1769 c_u_x4716_ 1
     x1770 c_e_x4717_ 1
     x1770 c_u_x4718_ 1
     x1771 c_e_x4719_ 1
     x1771 c_u_x4720_ 1
     x1772 c_e_x4721_ 1
     x1772 c_u_x4722_ 1
     x1773 c_e_x4723_ 1
     x1773 c_u_x4724_ 1
     x1774 c_e_x4725_ 1
     x1774 c_u_x4726_ 1
     x1775 c_e_x4727_ 1
     x1775 c_u_x4728_ 1
     x1776 c_e_x4729_ 1
     x1776 c_u_x4730_ 1
     x1777 c_e_x4731_ 1
     x1777 c_u_x4732_ 1
     x1778 c_e_x4733_ 1
     x1778 c_u_x4734_ 1
     x1779 c_e_x4735_ 1
     x1779 c_u_x4736_ 1
     x1780 c_e_x4737_ 1
     x1780 c_u_x4738_ 1
     x1781 c_e_x4739_ 1
     x1781 c_u_x4740_ 1
     x1782 c_e_x4741_ 1
     x1782 c_u_x4742_ 1
     x1783 c_e_x4743_ 1
     x1783 c_u_x4744_ 1
     x1784 c_e_x4745_ 1
     x1784 c_u_x4746_ 1
     x1785 c_e_x4747_ 1
     x1785 c_u_x4748_ 1
     x1786 c_e_x4749_ 1
     x1786 c_u_x4750_ 1
     x1787 c_e_x4751_ 1
     x1787 c_u_x4752_ 1
     x1788 c_e_x4753_ 1
     x1788 c_u_x4754_ 1
     x1789 c_e_x4755_ 1
     x1789 c_u_x4756_ 1
     x1790 c_e_x4757_ 1
     x1790 c_u_x4758_ 1
     x1791 c_e_x4759_ 1
     x1791 c_u_x4760_ 1
     x1792 c_e_x4761_ 1
     x1792 c_u_x4762_ 1
     x1793 c_e_x4763_ 1
     x1793 c_u_x4764_ 1
     x1794 c_e_x4765_ 1
     x1794 c_u_x4766_ 1
     x1795 c_e_x4767_ 1
     x1795 c_u_x4768_ 1
     x1796 c_e_x4769_ 1
     x1796 c_u_x4770_ 1
     x1797 c_e_x4771_ 1
     x1797 c_u_x4772_ 1
     x1798 c_e_x4773_ 1
     x1798 c_u_x4774_ 1
     x1799 c_e_x4775_ 1
     x1799 c_u_x4776_ 1
     x1800 c_e_x4777_ 1
     x1800 c_u_x4778_ 1
     x1801 c_e_x4779_ 1
     x1801 c_u_x4780_ 1
     x1802 c_e_x4781_ 1
     x1802 c_u_x4782_ 1
     x1803 c_e_x4783_ 1
     x1803 c_u_x4784_ 1
     x1804 c_e_x4785_ 1
     x1804 c_u_x4786_ 1
     x1805 c_e_x4787_ 1
     x1805 c_u_x4788_ 1
     x1806 c_e_x4789_ 1
     x1806 c_u_x4790_ 1
     x1807 c_e_x4791_ 1
     x1807 c_u_x4792_ 1
     x1808 c_e_x4793_ 1
     x1808 c_u_x4794_ 1
     x1809 c_e_x4795_ 1
     x1809 c_u_x4796_ 1
     x1810 c_e_x4797_ 1
     x1810 c_u_x4798_ 1
     x1811 c_e_x4799_ 1
     x1811 c_u_x4800_ 1
     x1812 c_e_x4801_ 1
     x1812 c_u_x4802_ 1
     x1813 c_e_x4803_ 1
     x1813 c_u_x4804_ 1
     x1814 c_e_x4805_ 1
     x1814 c_u_x4806_ 1
     x1815 c_e_x4807_ 1
     x1815 c_u_x4808_ 1
     x1816 c_e_x4809_ 1
     x1816 c_u_x4810_ 1
     x1817 c_e_x4811_ 1
     x1817 c_u_x4812_ 1
     x1818 c_e_x4813_ 1
     x1818 c_u_x4814_ 1
     x1819 c_e_x4815_ 1
     x1819 c_u_x4816_ 1
     x1820 c_e_x4817_ 1
     x1820 c_u_x4818_ 1
     x1821 c_e_x4819_ 1
     x1821 c_u_x4820_ 1
     x1822 c_e_x4821_ 1
     x1822 c_u_x4822_ 1
     x1823 c_e_x4823_ 1
     x1823 c_u_x4824_ 1
     x1824 c_e_x4825_ 1
     x1824 c_u_x4826_ 1
     x1825 x4687 1.8423847238302142e-05
     x1825 c_u_x4827_ 1
     x1826 x4687 3.6847694476604274e-06
     x1826 c_u_x4827_ 1
     x1827 x4687 0.00012675606899951875
     x1827 c_u_x4828_ 1
     x1828 x4687 2.5351213799903744e-05
     x1828 c_u_x4828_ 1
     x1829 x4687 1.8423847238302142e-05
     x1829 c_u_x4829_ 1
     x1829 c_u_x4830_ 1
     x1830 x4687 3.6847694476604274e-06
     x1830 c_u_x4830_ 1
     x1831 x4687 0.00056008495604438534
     x1831 c_u_x4831_ 1
     x1831 c_u_x4832_ 1
     x1832 x4687 0.00011201699120887704
     x1832 c_u_x4832_ 1
     x1833 x4687 0.00056008495604438534
     x1833 c_u_x4833_ 1
     x1833 c_u_x4834_ 1
     x1834 x4687 0.00011201699120887704
     x1834 c_u_x4834_ 1
     x1835 x4687 0.0011017460648504685
     x1835 c_u_x4835_ 1
     x1836 x4687 0.00022034921297009366
     x1836 c_u_x4835_ 1
     x1837 x4687 0.00054534587825374342
     x1837 c_u_x4836_ 1
     x1838 x4687 0.00010906917565074866
     x1838 c_u_x4836_ 1
     x1839 x4687 2.1813835130149726e-05
     x1839 c_u_x4836_ 1
     x1840 x4687 1.8423847238302142e-05
     x1840 c_u_x4837_ 1
     x1841 x4687 3.6847694476604274e-06
     x1841 c_u_x4837_ 1
     x1842 x4687 7.3695388953208526e-07
     x1842 c_u_x4837_ 1
     x1843 x4687 0.00012675606899951875
     x1843 c_u_x4838_ 1
     x1844 x4687 2.5351213799903744e-05
     x1844 c_u_x4838_ 1
     x1845 x4687 0.0011017460648504685
     x1845 c_u_x4839_ 1
     x1845 c_u_x4840_ 1
     x1846 x4687 0.00022034921297009366
     x1846 c_u_x4840_ 1
     x1847 x4687 0.00056008495604438534
     x1847 c_u_x4841_ 1
     x1847 c_u_x4842_ 1
     x1848 x4687 0.00011201699120887704
     x1848 c_u_x4842_ 1
     x1849 x4687 2.2403398241775401e-05
     x1849 c_u_x4842_ 1
     x1850 x4687 1.8423847238302142e-05
     x1850 c_u_x4843_ 1
     x1850 c_u_x4844_ 1
     x1851 x4687 3.6847694476604274e-06
     x1851 c_u_x4844_ 1
     x1852 x4687 7.3695388953208526e-07
     x1852 c_u_x4844_ 1
     x1853 x4687 0.00056008495604438534
     x1853 c_u_x4845_ 1
     x1853 c_u_x4846_ 1
     x1854 x4687 0.00011201699120887704
     x1854 c_u_x4846_ 1
     x1855 x4687 2.2403398241775401e-05
     x1855 c_u_x4846_ 1
     x1856 x4687 1.8423847238302142e-05
     x1856 c_u_x4847_ 1
     x1857 x4687 3.6847694476604274e-06
     x1857 c_u_x4847_ 1
     x1858 x4687 7.3695388953208526e-07
     x1858 c_u_x4847_ 1
     x1859 x4687 0.00011201699120887705
     x1859 c_u_x4848_ 1
     x1860 x4687 2.2403398241775405e-05
     x1860 c_u_x4848_ 1
     x1861 x4687 0.00032868143473131024
     x1861 c_u_x4849_ 1
     x1862 x4687 6.5736286946262035e-05
     x1862 c_u_x4849_ 1
     x1863 x4687 1.3147257389252403e-05
     x1863 c_u_x4849_ 1
     x1864 x4687 0.00056008495604438534
     x1864 c_u_x4850_ 1
     x1865 x4687 0.00011201699120887704
     x1865 c_u_x4850_ 1
     x1866 x4687 2.2403398241775401e-05
     x1866 c_u_x4850_ 1
     x1867 x4687 4.4806796483550796e-06
     x1867 c_u_x4850_ 1
     x1868 x4687 0.0003286814347313103
     x1868 c_u_x4851_ 1
     x1869 x4687 6.5736286946262048e-05
     x1869 c_u_x4851_ 1
     x1870 x4687 1.3147257389252405e-05
     x1870 c_u_x4851_ 1
     x1871 x4687 2.6294514778504808e-06
     x1871 c_u_x4851_ 1
     x1872 x4687 0.00056008495604438534
     x1872 c_u_x4852_ 1
     x1873 x4687 0.00011201699120887704
     x1873 c_u_x4852_ 1
     x1874 x4687 2.2403398241775401e-05
     x1874 c_u_x4852_ 1
     x1875 x4687 1.8423847238302142e-05
     x1875 c_u_x4853_ 1
     x1875 c_u_x4854_ 1
     x1876 x4687 3.6847694476604274e-06
     x1876 c_u_x4854_ 1
     x1877 x4687 7.3695388953208526e-07
     x1877 c_u_x4854_ 1
     x1878 x4687 1.8423847238302142e-05
     x1878 c_u_x4855_ 1
     x1878 c_u_x4856_ 1
     x1879 x4687 3.6847694476604274e-06
     x1879 c_u_x4856_ 1
     x1880 x4687 7.3695388953208526e-07
     x1880 c_u_x4856_ 1
     x1881 x4687 1.4739077790641704e-07
     x1881 c_u_x4856_ 1
     x1882 x4687 0.0003286814347313103
     x1882 c_u_x4857_ 1
     x1882 c_u_x4858_ 1
     x1883 x4687 6.5736286946262048e-05
     x1883 c_u_x4858_ 1
     x1884 x4687 1.3147257389252405e-05
     x1884 c_u_x4858_ 1
     x1885 x4687 2.6294514778504808e-06
     x1885 c_u_x4858_ 1
     x1886 x4687 1.8423847238302142e-05
     x1886 c_u_x4859_ 1
     x1886 c_u_x4860_ 1
     x1887 x4687 3.6847694476604274e-06
     x1887 c_u_x4860_ 1
     x1888 x4687 7.3695388953208526e-07
     x1888 c_u_x4860_ 1
     x1889 x4687 1.4739077790641704e-07
     x1889 c_u_x4860_ 1
     x1890 x4687 0.00011201699120887705
     x1890 c_u_x4861_ 1
     x1890 c_u_x4862_ 1
     x1891 x4687 2.2403398241775405e-05
     x1891 c_u_x4862_ 1
     x1892 x4687 4.4806796483550796e-06
     x1892 c_u_x4862_ 1
     x1893 x4687 0.0011017460648504685
     x1893 c_u_x4863_ 1
     x1894 x4687 0.00022034921297009366
     x1894 c_u_x4863_ 1
     x1895 x4687 4.4069842594018722e-05
     x1895 c_u_x4863_ 1
     x1896 x4687 0.00056008495604438534
     x1896 c_u_x4864_ 1
     x1897 x4687 0.00011201699120887704
     x1897 c_u_x4864_ 1
     x1898 x4687 2.2403398241775401e-05
     x1898 c_u_x4864_ 1
     x1899 x4687 4.4806796483550796e-06
     x1899 c_u_x4864_ 1
     x1900 x4687 0.0003286814347313103
     x1900 c_u_x4865_ 1
     x1901 x4687 6.5736286946262048e-05
     x1901 c_u_x4865_ 1
     x1902 x4687 1.3147257389252405e-05
     x1902 c_u_x4865_ 1
     x1903 x4687 2.6294514778504808e-06
     x1903 c_u_x4865_ 1
     x1904 x4687 5.2589029557009602e-07
     x1904 c_u_x4865_ 1
     x1905 x4687 0.001643407173656552
     x1905 c_u_x4866_ 1
     x1906 x4687 0.0003286814347313103
     x1906 c_u_x4866_ 1
     x1907 x4687 6.5736286946262048e-05
     x1907 c_u_x4866_ 1
     x1908 x4687 1.3147257389252408e-05
     x1908 c_u_x4866_ 1
     x1909 x4687 2.6294514778504808e-06
     x1909 c_u_x4866_ 1
     x1910 x4687 0.001643407173656552
     x1910 c_u_x4867_ 1
     x1911 x4687 0.0003286814347313103
     x1911 c_u_x4867_ 1
     x1912 x4687 6.5736286946262048e-05
     x1912 c_u_x4867_ 1
     x1913 x4687 1.3147257389252408e-05
     x1913 c_u_x4867_ 1
     x1914 x4687 0.00011201699120887705
     x1914 c_u_x4868_ 1
     x1915 x4687 2.2403398241775405e-05
     x1915 c_u_x4868_ 1
     x1916 x4687 0.00056008495604438534
     x1916 c_u_x4869_ 1
     x1916 c_u_x4870_ 1
     x1917 x4687 0.00011201699120887704
     x1917 c_u_x4870_ 1
     x1918 x4687 0.0011017460648504685
     x1918 c_u_x4871_ 1
     x1918 c_u_x4872_ 1
     x1919 x4687 0.00022034921297009366
     x1919 c_u_x4872_ 1
     x1920 x4687 4.4069842594018722e-05
     x1920 c_u_x4872_ 1
     x1921 x4687 8.813968518803743e-06
     x1921 c_u_x4872_ 1
     x1922 x4687 1.8423847238302142e-05
     x1922 c_u_x4873_ 1
     x1922 c_u_x4874_ 1
     x1923 x4687 3.6847694476604274e-06
     x1923 c_u_x4874_ 1
     x1924 x4687 7.3695388953208526e-07
     x1924 c_u_x4874_ 1
     x1925 x4687 1.4739077790641704e-07
     x1925 c_u_x4874_ 1
     x1926 x4687 2.9478155581283402e-08
     x1926 c_u_x4874_ 1
     x1927 x4687 0.0011017460648504685
     x1927 c_u_x4875_ 1
     x1927 c_u_x4876_ 1
     x1928 x4687 0.00022034921297009366
     x1928 c_u_x4876_ 1
     x1929 x4687 4.4069842594018722e-05
     x1929 c_u_x4876_ 1
     x1930 x4687 8.813968518803743e-06
     x1930 c_u_x4876_ 1
     x1931 x4687 1.762793703760748e-06
     x1931 c_u_x4876_ 1
     x1932 x4687 1.8423847238302142e-05
     x1932 c_u_x4877_ 1
     x1932 c_u_x4878_ 1
     x1933 x4687 3.6847694476604274e-06
     x1933 c_u_x4878_ 1
     x1934 x4687 7.3695388953208526e-07
     x1934 c_u_x4878_ 1
     x1935 x4687 1.4739077790641704e-07
     x1935 c_u_x4878_ 1
     x1936 x4687 2.9478155581283402e-08
     x1936 c_u_x4878_ 1
     x1937 x4687 5.8956311162566792e-09
     x1937 c_u_x4878_ 1
     x1938 x4687 0.00065367810001496027
     x1938 c_u_x4879_ 1
     x1938 c_u_x4880_ 1
     x1939 x4687 0.00013073562000299202
     x1939 c_u_x4880_ 1
     x1940 x4687 2.6147124000598396e-05
     x1940 c_u_x4880_ 1
     x1941 x4687 5.2294248001196786e-06
     x1941 c_u_x4880_ 1
     x1942 x4687 1.0458849600239355e-06
     x1942 c_u_x4880_ 1
     x1943 x4687 2.0917699200478705e-07
     x1943 c_u_x4880_ 1
     x1944 x4687 0.00065367810001496027
     x1944 c_u_x4881_ 1
     x1945 x4687 0.00013073562000299202
     x1945 c_u_x4881_ 1
     x1946 x4687 2.6147124000598396e-05
     x1946 c_u_x4881_ 1
     x1947 x4687 5.2294248001196786e-06
     x1947 c_u_x4881_ 1
     x1948 x4687 1.0458849600239355e-06
     x1948 c_u_x4881_ 1
     x1949 x4687 0.001643407173656552
     x1949 c_u_x4882_ 1
     x1950 x4687 0.0003286814347313103
     x1950 c_u_x4882_ 1
     x1951 x4687 6.5736286946262048e-05
     x1951 c_u_x4882_ 1
     x1952 x4687 1.3147257389252408e-05
     x1952 c_u_x4882_ 1
     x1953 x4687 2.6294514778504808e-06
     x1953 c_u_x4882_ 1
     x1954 x4687 5.2589029557009602e-07
     x1954 c_u_x4882_ 1
     x1955 x4687 1.0517805911401919e-07
     x1955 c_u_x4882_ 1
     x1956 x4687 0.00056008495604438534
     x1956 c_u_x4883_ 1
     x1957 x4687 0.00011201699120887704
     x1957 c_u_x4883_ 1
     x1958 x4687 2.2403398241775401e-05
     x1958 c_u_x4883_ 1
     x1959 x4687 4.4806796483550796e-06
     x1959 c_u_x4883_ 1
     x1960 x4687 8.9613592967101577e-07
     x1960 c_u_x4883_ 1
     x1961 x4687 1.7922718593420312e-07
     x1961 c_u_x4883_ 1
     x1962 x4687 0.00022034921297009368
     x1962 c_u_x4884_ 1
     x1963 x4687 4.4069842594018728e-05
     x1963 c_u_x4884_ 1
     x1964 x4687 8.813968518803743e-06
     x1964 c_u_x4884_ 1
     x1965 x4687 1.7627937037607483e-06
     x1965 c_u_x4884_ 1
     x1966 x4687 3.525587407521496e-07
     x1966 c_u_x4884_ 1
     x1967 x4687 7.0511748150429904e-08
     x1967 c_u_x4884_ 1
     x1968 x4687 1.8423847238302142e-05
     x1968 c_u_x4885_ 1
     x1969 x4687 3.6847694476604274e-06
     x1969 c_u_x4885_ 1
     x1970 x4687 7.3695388953208526e-07
     x1970 c_u_x4885_ 1
     x1971 x4687 1.4739077790641704e-07
     x1971 c_u_x4885_ 1
     x1972 x4687 2.9478155581283402e-08
     x1972 c_u_x4885_ 1
     x1973 x4687 5.8956311162566792e-09
     x1973 c_u_x4885_ 1
     x1974 x4687 0.00056008495604438534
     x1974 c_u_x4886_ 1
     x1975 x4687 0.00011201699120887704
     x1975 c_u_x4886_ 1
     x1976 x4687 2.2403398241775401e-05
     x1976 c_u_x4886_ 1
     x1977 x4687 4.4806796483550796e-06
     x1977 c_u_x4886_ 1
     x1978 x4687 8.9613592967101577e-07
     x1978 c_u_x4886_ 1
     x1979 x4687 1.7922718593420312e-07
     x1979 c_u_x4886_ 1
     x1980 x4687 0.0011017460648504685
     x1980 c_u_x4887_ 1
     x1980 c_u_x4888_ 1
     x1981 x4687 0.00022034921297009366
     x1981 c_u_x4888_ 1
     x1982 x4687 4.4069842594018722e-05
     x1982 c_u_x4888_ 1
     x1983 x4687 8.813968518803743e-06
     x1983 c_u_x4888_ 1
     x1984 x4687 1.762793703760748e-06
     x1984 c_u_x4888_ 1
     x1985 x4687 1.8423847238302142e-05
     x1985 c_u_x4889_ 1
     x1985 c_u_x4890_ 1
     x1986 x4687 3.6847694476604274e-06
     x1986 c_u_x4890_ 1
     x1987 x4687 7.3695388953208526e-07
     x1987 c_u_x4890_ 1
     x1988 x4687 1.4739077790641704e-07
     x1988 c_u_x4890_ 1
     x1989 x4687 2.9478155581283402e-08
     x1989 c_u_x4890_ 1
     x1990 x4687 1.8423847238302142e-05
     x1990 c_u_x4891_ 1
     x1990 c_u_x4892_ 1
     x1991 x4687 3.6847694476604274e-06
     x1991 c_u_x4892_ 1
     x1992 x4687 7.3695388953208526e-07
     x1992 c_u_x4892_ 1
     x1993 x4687 1.8423847238302142e-05
     x1993 c_u_x4893_ 1
     x1993 c_u_x4894_ 1
     x1994 x4687 3.6847694476604274e-06
     x1994 c_u_x4894_ 1
     x1995 x4687 7.3695388953208526e-07
     x1995 c_u_x4894_ 1
     x1996 x4687 1.8423847238302142e-05
     x1996 c_u_x4895_ 1
     x1996 c_u_x4896_ 1
     x1997 x4687 3.6847694476604274e-06
     x1997 c_u_x4896_ 1
     x1998 x4687 0.002185068282462635
     x1998 c_u_x4897_ 1
     x1998 c_u_x4898_ 1
     x1999 x4687 0.00043701365649252688
     x1999 c_u_x4898_ 1
     x2000 x4687 8.7402731298505355e-05
     x2000 c_u_x4898_ 1
     x2001 x4687 0.001643407173656552
     x2001 c_u_x4899_ 1
     x2001 c_u_x4900_ 1
     x2002 x4687 0.0003286814347313103
     x2002 c_u_x4900_ 1
     x2003 x4687 6.5736286946262048e-05
     x2003 c_u_x4900_ 1
     x2004 x4687 1.3147257389252408e-05
     x2004 c_u_x4900_ 1
     x2005 x4687 1.8423847238302142e-05
     x2005 c_u_x4901_ 1
     x2005 c_u_x4902_ 1
     x2006 x4687 3.6847694476604274e-06
     x2006 c_u_x4902_ 1
     x2007 x4687 7.3695388953208526e-07
     x2007 c_u_x4902_ 1
     x2008 x4687 1.4739077790641704e-07
     x2008 c_u_x4902_ 1
     x2009 x4687 2.9478155581283402e-08
     x2009 c_u_x4902_ 1
     x2010 x4687 0.00065367810001496027
     x2010 c_u_x4903_ 1
     x2010 c_u_x4904_ 1
     x2011 x4687 0.00013073562000299202
     x2011 c_u_x4904_ 1
     x2012 x4687 2.6147124000598396e-05
     x2012 c_u_x4904_ 1
     x2013 x4687 5.2294248001196786e-06
     x2013 c_u_x4904_ 1
     x2014 x4687 1.0458849600239355e-06
     x2014 c_u_x4904_ 1
     x2015 x4687 2.0917699200478705e-07
     x2015 c_u_x4904_ 1
     x2016 x4687 0.0012100782866116854
     x2016 c_u_x4905_ 1
     x2016 c_u_x4906_ 1
     x2017 x4687 0.00024201565732233702
     x2017 c_u_x4906_ 1
     x2018 x4687 4.8403131464467395e-05
     x2018 c_u_x4906_ 1
     x2019 x4687 9.6806262928934777e-06
     x2019 c_u_x4906_ 1
     x2020 x4687 1.9361252585786949e-06
     x2020 c_u_x4906_ 1
     x2021 x4687 3.8722505171573892e-07
     x2021 c_u_x4906_ 1
     x2022 x4687 0.00022034921297009368
     x2022 c_u_x4907_ 1
     x2022 c_u_x4908_ 1
     x2023 x4687 4.4069842594018728e-05
     x2023 c_u_x4908_ 1
     x2024 x4687 8.813968518803743e-06
     x2024 c_u_x4908_ 1
     x2025 x4687 1.7627937037607483e-06
     x2025 c_u_x4908_ 1
     x2026 x4687 3.525587407521496e-07
     x2026 c_u_x4908_ 1
     x2027 x4687 7.0511748150429904e-08
     x2027 c_u_x4908_ 1
     x2028 x4687 1.4102349630085977e-08
     x2028 c_u_x4908_ 1
     x2029 x4687 2.820469926017195e-09
     x2029 c_u_x4908_ 1
     x2030 x4687 0.001643407173656552
     x2030 c_u_x4909_ 1
     x2031 x4687 0.0003286814347313103
     x2031 c_u_x4909_ 1
     x2032 x4687 6.5736286946262048e-05
     x2032 c_u_x4909_ 1
     x2033 x4687 1.3147257389252408e-05
     x2033 c_u_x4909_ 1
     x2034 x4687 2.6294514778504808e-06
     x2034 c_u_x4909_ 1
     x2035 x4687 5.2589029557009602e-07
     x2035 c_u_x4909_ 1
     x2036 x4687 1.0517805911401919e-07
     x2036 c_u_x4909_ 1
     x2037 x4687 0.001643407173656552
     x2037 c_u_x4910_ 1
     x2038 x4687 0.0003286814347313103
     x2038 c_u_x4910_ 1
     x2039 x4687 6.5736286946262048e-05
     x2039 c_u_x4910_ 1
     x2040 x4687 1.3147257389252408e-05
     x2040 c_u_x4910_ 1
     x2041 x4687 2.6294514778504808e-06
     x2041 c_u_x4910_ 1
     x2042 x4687 5.2589029557009602e-07
     x2042 c_u_x4910_ 1
     x2043 x4687 1.0517805911401919e-07
     x2043 c_u_x4910_ 1
     x2044 x4687 0.002185068282462635
     x2044 c_u_x4911_ 1
     x2045 x4687 0.00043701365649252688
     x2045 c_u_x4911_ 1
     x2046 x4687 8.7402731298505355e-05
     x2046 c_u_x4911_ 1
     x2047 x4687 1.748054625970107e-05
     x2047 c_u_x4911_ 1
     x2048 x4687 3.496109251940213e-06
     x2048 c_u_x4911_ 1
     x2049 x4687 6.9922185038804239e-07
     x2049 c_u_x4911_ 1
     x2050 x4687 0.001643407173656552
     x2050 c_u_x4912_ 1
     x2051 x4687 0.0003286814347313103
     x2051 c_u_x4912_ 1
     x2052 x4687 6.5736286946262048e-05
     x2052 c_u_x4912_ 1
     x2053 x4687 1.3147257389252408e-05
     x2053 c_u_x4912_ 1
     x2054 x4687 2.6294514778504808e-06
     x2054 c_u_x4912_ 1
     x2055 x4687 5.2589029557009602e-07
     x2055 c_u_x4912_ 1
     x2056 x4687 0.00056008495604438534
     x2056 c_u_x4913_ 1
     x2057 x4687 0.00011201699120887704
     x2057 c_u_x4913_ 1
     x2058 x4687 2.2403398241775401e-05
     x2058 c_u_x4913_ 1
     x2059 x4687 4.4806796483550796e-06
     x2059 c_u_x4913_ 1
     x2060 x4687 8.9613592967101577e-07
     x2060 c_u_x4913_ 1
     x2061 x4687 1.7922718593420312e-07
     x2061 c_u_x4913_ 1
     x2062 x4687 3.5845437186840617e-08
     x2062 c_u_x4913_ 1
     x2063 x4687 7.1690874373681217e-09
     x2063 c_u_x4913_ 1
     x2064 x4687 1.4338174874736238e-09
     x2064 c_u_x4913_ 1
     x2065 x4687 0.001643407173656552
     x2065 c_u_x4914_ 1
     x2066 x4687 0.0003286814347313103
     x2066 c_u_x4914_ 1
     x2067 x4687 6.5736286946262048e-05
     x2067 c_u_x4914_ 1
     x2068 x4687 1.3147257389252408e-05
     x2068 c_u_x4914_ 1
     x2069 x4687 2.6294514778504808e-06
     x2069 c_u_x4914_ 1
     x2070 x4687 5.2589029557009602e-07
     x2070 c_u_x4914_ 1
     x2071 x4687 1.0517805911401919e-07
     x2071 c_u_x4914_ 1
     x2072 x4687 2.1035611822803833e-08
     x2072 c_u_x4914_ 1
     x2073 x4687 4.2071223645607654e-09
     x2073 c_u_x4914_ 1
     x2074 x4687 8.4142447291215297e-10
     x2074 c_u_x4914_ 1
     x2075 x4687 1.8423847238302142e-05
     x2075 c_u_x4915_ 1
     x2075 c_u_x4916_ 1
     x2076 x4687 3.6847694476604274e-06
     x2076 c_u_x4916_ 1
     x2077 x4687 7.3695388953208526e-07
     x2077 c_u_x4916_ 1
     x2078 x4687 1.4739077790641704e-07
     x2078 c_u_x4916_ 1
     x2079 x4687 2.9478155581283402e-08
     x2079 c_u_x4916_ 1
     x2080 x4687 5.8956311162566792e-09
     x2080 c_u_x4916_ 1
     x2081 x4687 1.1791262232513355e-09
     x2081 c_u_x4916_ 1
     x2082 x4687 2.3582524465026707e-10
     x2082 c_u_x4916_ 1
     x2083 x4687 4.7165048930053396e-11
     x2083 c_u_x4916_ 1
     x2084 x4687 0.001643407173656552
     x2084 c_u_x4917_ 1
     x2084 c_u_x4918_ 1
     x2085 x4687 0.0003286814347313103
     x2085 c_u_x4918_ 1
     x2086 x4687 6.5736286946262048e-05
     x2086 c_u_x4918_ 1
     x2087 x4687 1.3147257389252408e-05
     x2087 c_u_x4918_ 1
     x2088 x4687 2.6294514778504808e-06
     x2088 c_u_x4918_ 1
     x2089 x4687 5.2589029557009602e-07
     x2089 c_u_x4918_ 1
     x2090 x4687 1.0517805911401919e-07
     x2090 c_u_x4918_ 1
     x2091 x4687 0.00056008495604438534
     x2091 c_u_x4919_ 1
     x2091 c_u_x4920_ 1
     x2092 x4687 0.00011201699120887704
     x2092 c_u_x4920_ 1
     x2093 x4687 2.2403398241775401e-05
     x2093 c_u_x4920_ 1
     x2094 x4687 4.4806796483550796e-06
     x2094 c_u_x4920_ 1
     x2095 x4687 8.9613592967101577e-07
     x2095 c_u_x4920_ 1
     x2096 x4687 1.8423847238302142e-05
     x2096 c_u_x4921_ 1
     x2096 c_u_x4922_ 1
     x2097 x4687 3.6847694476604274e-06
     x2097 c_u_x4922_ 1
     x2098 x4687 7.3695388953208526e-07
     x2098 c_u_x4922_ 1
     x2099 x4687 0.00056008495604438534
     x2099 c_u_x4923_ 1
     x2099 c_u_x4924_ 1
     x2100 x4687 0.00011201699120887704
     x2100 c_u_x4924_ 1
     x2101 x4687 0.001643407173656552
     x2101 c_u_x4925_ 1
     x2101 c_u_x4926_ 1
     x2102 x4687 0.0003286814347313103
     x2102 c_u_x4926_ 1
     x2103 x4687 6.5736286946262048e-05
     x2103 c_u_x4926_ 1
     x2104 x4687 0.00056008495604438534
     x2104 c_u_x4927_ 1
     x2104 c_u_x4928_ 1
     x2105 x4687 0.00011201699120887704
     x2105 c_u_x4928_ 1
     x2106 x4687 2.2403398241775401e-05
     x2106 c_u_x4928_ 1
     x2107 x4687 4.4806796483550796e-06
     x2107 c_u_x4928_ 1
     x2108 x4687 0.001643407173656552
     x2108 c_u_x4929_ 1
     x2108 c_u_x4930_ 1
     x2109 x4687 0.0003286814347313103
     x2109 c_u_x4930_ 1
     x2110 x4687 6.5736286946262048e-05
     x2110 c_u_x4930_ 1
     x2111 x4687 1.3147257389252408e-05
     x2111 c_u_x4930_ 1
     x2112 x4687 2.6294514778504808e-06
     x2112 c_u_x4930_ 1
     x2113 x4687 5.2589029557009602e-07
     x2113 c_u_x4930_ 1
     x2114 x4687 0.00056008495604438534
     x2114 c_u_x4931_ 1
     x2114 c_u_x4932_ 1
     x2115 x4687 0.00011201699120887704
     x2115 c_u_x4932_ 1
     x2116 x4687 2.2403398241775401e-05
     x2116 c_u_x4932_ 1
     x2117 x4687 4.4806796483550796e-06
     x2117 c_u_x4932_ 1
     x2118 x4687 8.9613592967101577e-07
     x2118 c_u_x4932_ 1
     x2119 x4687 0.00056008495604438534
     x2119 c_u_x4933_ 1
     x2119 c_u_x4934_ 1
     x2120 x4687 0.00011201699120887704
     x2120 c_u_x4934_ 1
     x2121 x4687 2.2403398241775401e-05
     x2121 c_u_x4934_ 1
     x2122 x4687 4.4806796483550796e-06
     x2122 c_u_x4934_ 1
     x2123 x4687 8.9613592967101577e-07
     x2123 c_u_x4934_ 1
     x2124 x4687 1.7922718593420312e-07
     x2124 c_u_x4934_ 1
     x2125 x4687 0.0011017460648504685
     x2125 c_u_x4935_ 1
     x2125 c_u_x4936_ 1
     x2126 x4687 0.00022034921297009366
     x2126 c_u_x4936_ 1
     x2127 x4687 4.4069842594018722e-05
     x2127 c_u_x4936_ 1
     x2128 x4687 8.813968518803743e-06
     x2128 c_u_x4936_ 1
     x2129 x4687 1.762793703760748e-06
     x2129 c_u_x4936_ 1
     x2130 x4687 3.5255874075214954e-07
     x2130 c_u_x4936_ 1
     x2131 x4687 7.051174815042989e-08
     x2131 c_u_x4936_ 1
     x2132 x4687 0.001643407173656552
     x2132 c_u_x4937_ 1
     x2133 x4687 0.0003286814347313103
     x2133 c_u_x4937_ 1
     x2134 x4687 6.5736286946262048e-05
     x2134 c_u_x4937_ 1
     x2135 x4687 1.3147257389252408e-05
     x2135 c_u_x4937_ 1
     x2136 x4687 2.6294514778504808e-06
     x2136 c_u_x4937_ 1
     x2137 x4687 5.2589029557009602e-07
     x2137 c_u_x4937_ 1
     x2138 x4687 0.0027267293912687182
     x2138 c_u_x4938_ 1
     x2139 x4687 0.00054534587825374352
     x2139 c_u_x4938_ 1
     x2140 x4687 0.00010906917565074868
     x2140 c_u_x4938_ 1
     x2141 x4687 2.1813835130149733e-05
     x2141 c_u_x4938_ 1
     x2142 x4687 4.3627670260299447e-06
     x2142 c_u_x4938_ 1
     x2143 x4687 8.7255340520598886e-07
     x2143 c_u_x4938_ 1
     x2144 x4687 0.0010870069870598266
     x2144 c_u_x4939_ 1
     x2145 x4687 0.00021740139741196528
     x2145 c_u_x4939_ 1
     x2146 x4687 4.3480279482393043e-05
     x2146 c_u_x4939_ 1
     x2147 x4687 8.6960558964786072e-06
     x2147 c_u_x4939_ 1
     x2148 x4687 1.739211179295721e-06
     x2148 c_u_x4939_ 1
     x2149 x4687 3.4784223585914412e-07
     x2149 c_u_x4939_ 1
     x2150 x4687 0.00032868143473131035
     x2150 c_u_x4940_ 1
     x2151 x4687 6.5736286946262062e-05
     x2151 c_u_x4940_ 1
     x2152 x4687 1.3147257389252408e-05
     x2152 c_u_x4940_ 1
     x2153 x4687 2.6294514778504813e-06
     x2153 c_u_x4940_ 1
     x2154 x4687 5.2589029557009612e-07
     x2154 c_u_x4940_ 1
     x2155 x4687 1.0517805911401919e-07
     x2155 c_u_x4940_ 1
     x2156 x4687 2.1035611822803833e-08
     x2156 c_u_x4940_ 1
     x2157 x4687 1.8423847238302142e-05
     x2157 c_u_x4941_ 1
     x2158 x4687 3.6847694476604274e-06
     x2158 c_u_x4941_ 1
     x2159 x4687 7.3695388953208526e-07
     x2159 c_u_x4941_ 1
     x2160 x4687 1.4739077790641704e-07
     x2160 c_u_x4941_ 1
     x2161 x4687 2.9478155581283402e-08
     x2161 c_u_x4941_ 1
     x2162 x4687 5.8956311162566792e-09
     x2162 c_u_x4941_ 1
     x2163 x4687 1.1791262232513355e-09
     x2163 c_u_x4941_ 1
     x2164 x4687 2.3582524465026707e-10
     x2164 c_u_x4941_ 1
     x2165 x4687 0.001643407173656552
     x2165 c_u_x4942_ 1
     x2166 x4687 0.0003286814347313103
     x2166 c_u_x4942_ 1
     x2167 x4687 6.5736286946262048e-05
     x2167 c_u_x4942_ 1
     x2168 x4687 1.3147257389252408e-05
     x2168 c_u_x4942_ 1
     x2169 x4687 2.6294514778504808e-06
     x2169 c_u_x4942_ 1
     x2170 x4687 5.2589029557009602e-07
     x2170 c_u_x4942_ 1
     x2171 x4687 1.0517805911401919e-07
     x2171 c_u_x4942_ 1
     x2172 x4687 2.1035611822803833e-08
     x2172 c_u_x4942_ 1
     x2173 x4687 4.2071223645607654e-09
     x2173 c_u_x4942_ 1
     x2174 x4687 1.8423847238302142e-05
     x2174 c_u_x4943_ 1
     x2174 c_u_x4944_ 1
     x2175 x4687 3.6847694476604274e-06
     x2175 c_u_x4944_ 1
     x2176 x4687 7.3695388953208526e-07
     x2176 c_u_x4944_ 1
     x2177 x4687 1.4739077790641704e-07
     x2177 c_u_x4944_ 1
     x2178 x4687 2.9478155581283402e-08
     x2178 c_u_x4944_ 1
     x2179 x4687 5.8956311162566792e-09
     x2179 c_u_x4944_ 1
     x2180 x4687 1.1791262232513355e-09
     x2180 c_u_x4944_ 1
     x2181 x4687 2.3582524465026707e-10
     x2181 c_u_x4944_ 1
     x2182 x4687 4.7165048930053396e-11
     x2182 c_u_x4944_ 1
     x2183 x4687 1.8423847238302142e-05
     x2183 c_u_x4945_ 1
     x2183 c_u_x4946_ 1
     x2184 x4687 3.6847694476604274e-06
     x2184 c_u_x4946_ 1
     x2185 x4687 7.3695388953208526e-07
     x2185 c_u_x4946_ 1
     x2186 x4687 1.4739077790641704e-07
     x2186 c_u_x4946_ 1
     x2187 x4687 2.9478155581283402e-08
     x2187 c_u_x4946_ 1
     x2188 x4687 5.8956311162566792e-09
     x2188 c_u_x4946_ 1
     x2189 x4687 1.1791262232513355e-09
     x2189 c_u_x4946_ 1
     x2190 x4687 2.3582524465026707e-10
     x2190 c_u_x4946_ 1
     x2191 x4687 1.8423847238302142e-05
     x2191 c_u_x4947_ 1
     x2191 c_u_x4948_ 1
     x2192 x4687 3.6847694476604274e-06
     x2192 c_u_x4948_ 1
     x2193 x4687 7.3695388953208526e-07
     x2193 c_u_x4948_ 1
     x2194 x4687 1.4739077790641704e-07
     x2194 c_u_x4948_ 1
     x2195 x4687 2.9478155581283402e-08
     x2195 c_u_x4948_ 1
     x2196 x4687 5.8956311162566792e-09
     x2196 c_u_x4948_ 1
     x2197 x4687 1.8423847238302142e-05
     x2197 c_u_x4949_ 1
     x2197 c_u_x4950_ 1
     x2198 x4687 3.6847694476604274e-06
     x2198 c_u_x4950_ 1
     x2199 x4687 7.3695388953208526e-07
     x2199 c_u_x4950_ 1
     x2200 x4687 1.4739077790641704e-07
     x2200 c_u_x4950_ 1
     x2201 x4687 2.9478155581283402e-08
     x2201 c_u_x4950_ 1
     x2202 x4687 1.8423847238302142e-05
     x2202 c_u_x4951_ 1
     x2202 c_u_x4952_ 1
     x2203 x4687 3.6847694476604274e-06
     x2203 c_u_x4952_ 1
     x2204 x4687 1.8423847238302142e-05
     x2204 c_u_x4953_ 1
     x2204 c_u_x4954_ 1
     x2205 x4687 3.6847694476604274e-06
     x2205 c_u_x4954_ 1
     x2206 x4687 0.0011017460648504685
     x2206 c_u_x4955_ 1
     x2206 c_u_x4956_ 1
     x2207 x4687 0.00022034921297009366
     x2207 c_u_x4956_ 1
     x2208 x4687 4.4069842594018722e-05
     x2208 c_u_x4956_ 1
     x2209 x4687 1.8423847238302142e-05
     x2209 c_u_x4957_ 1
     x2209 c_u_x4958_ 1
     x2210 x4687 3.6847694476604274e-06
     x2210 c_u_x4958_ 1
     x2211 x4687 7.3695388953208526e-07
     x2211 c_u_x4958_ 1
     x2212 x4687 1.4739077790641704e-07
     x2212 c_u_x4958_ 1
     x2213 x4687 0.00056008495604438534
     x2213 c_u_x4959_ 1
     x2213 c_u_x4960_ 1
     x2214 x4687 0.00011201699120887704
     x2214 c_u_x4960_ 1
     x2215 x4687 2.2403398241775401e-05
     x2215 c_u_x4960_ 1
     x2216 x4687 4.4806796483550796e-06
     x2216 c_u_x4960_ 1
     x2217 x4687 8.9613592967101577e-07
     x2217 c_u_x4960_ 1
     x2218 x4687 1.7922718593420312e-07
     x2218 c_u_x4960_ 1
     x2219 x4687 0.001643407173656552
     x2219 c_u_x4961_ 1
     x2219 c_u_x4962_ 1
     x2220 x4687 0.0003286814347313103
     x2220 c_u_x4962_ 1
     x2221 x4687 6.5736286946262048e-05
     x2221 c_u_x4962_ 1
     x2222 x4687 1.3147257389252408e-05
     x2222 c_u_x4962_ 1
     x2223 x4687 2.6294514778504808e-06
     x2223 c_u_x4962_ 1
     x2224 x4687 5.2589029557009602e-07
     x2224 c_u_x4962_ 1
     x2225 x4687 0.00087034254353739345
     x2225 c_u_x4963_ 1
     x2225 c_u_x4964_ 1
     x2226 x4687 0.00017406850870747866
     x2226 c_u_x4964_ 1
     x2227 x4687 3.4813701741495723e-05
     x2227 c_u_x4964_ 1
     x2228 x4687 6.9627403482991429e-06
     x2228 c_u_x4964_ 1
     x2229 x4687 1.3925480696598283e-06
     x2229 c_u_x4964_ 1
     x2230 x4687 2.7850961393196557e-07
     x2230 c_u_x4964_ 1
     x2231 x4687 0.00054534587825374352
     x2231 c_u_x4965_ 1
     x2231 c_u_x4966_ 1
     x2232 x4687 0.00010906917565074868
     x2232 c_u_x4966_ 1
     x2233 x4687 2.181383513014973e-05
     x2233 c_u_x4966_ 1
     x2234 x4687 4.3627670260299456e-06
     x2234 c_u_x4966_ 1
     x2235 x4687 8.7255340520598886e-07
     x2235 c_u_x4966_ 1
     x2236 x4687 1.7451068104119772e-07
     x2236 c_u_x4966_ 1
     x2237 x4687 0.0022934005042238516
     x2237 c_u_x4967_ 1
     x2237 c_u_x4968_ 1
     x2238 x4687 0.00045868010084477024
     x2238 c_u_x4968_ 1
     x2239 x4687 9.1736020168954022e-05
     x2239 c_u_x4968_ 1
     x2240 x4687 1.8347204033790801e-05
     x2240 c_u_x4968_ 1
     x2241 x4687 3.6694408067581593e-06
     x2241 c_u_x4968_ 1
     x2242 x4687 7.3388816135163166e-07
     x2242 c_u_x4968_ 1
     x2243 x4687 0.001643407173656552
     x2243 c_u_x4969_ 1
     x2244 x4687 0.0003286814347313103
     x2244 c_u_x4969_ 1
     x2245 x4687 6.5736286946262048e-05
     x2245 c_u_x4969_ 1
     x2246 x4687 1.3147257389252408e-05
     x2246 c_u_x4969_ 1
     x2247 x4687 2.6294514778504808e-06
     x2247 c_u_x4969_ 1
     x2248 x4687 5.2589029557009602e-07
     x2248 c_u_x4969_ 1
     x2249 x4687 0.001643407173656552
     x2249 c_u_x4970_ 1
     x2250 x4687 0.0003286814347313103
     x2250 c_u_x4970_ 1
     x2251 x4687 6.5736286946262048e-05
     x2251 c_u_x4970_ 1
     x2252 x4687 1.3147257389252408e-05
     x2252 c_u_x4970_ 1
     x2253 x4687 2.6294514778504808e-06
     x2253 c_u_x4970_ 1
     x2254 x4687 5.2589029557009602e-07
     x2254 c_u_x4970_ 1
     x2255 x4687 0.001643407173656552
     x2255 c_u_x4971_ 1
     x2256 x4687 0.0003286814347313103
     x2256 c_u_x4971_ 1
     x2257 x4687 6.5736286946262048e-05
     x2257 c_u_x4971_ 1
     x2258 x4687 1.3147257389252408e-05
     x2258 c_u_x4971_ 1
     x2259 x4687 2.6294514778504808e-06
     x2259 c_u_x4971_ 1
     x2260 x4687 5.2589029557009602e-07
     x2260 c_u_x4971_ 1
     x2261 x4687 0.0011017460648504685
     x2261 c_u_x4972_ 1
     x2262 x4687 0.00022034921297009366
     x2262 c_u_x4972_ 1
     x2263 x4687 4.4069842594018722e-05
     x2263 c_u_x4972_ 1
     x2264 x4687 8.813968518803743e-06
     x2264 c_u_x4972_ 1
     x2265 x4687 1.762793703760748e-06
     x2265 c_u_x4972_ 1
     x2266 x4687 3.5255874075214954e-07
     x2266 c_u_x4972_ 1
     x2267 x4687 7.051174815042989e-08
     x2267 c_u_x4972_ 1
     x2268 x4687 0.0011017460648504685
     x2268 c_u_x4973_ 1
     x2268 c_u_x4974_ 1
     x2269 x4687 0.00022034921297009366
     x2269 c_u_x4974_ 1
     x2270 x4687 4.4069842594018722e-05
     x2270 c_u_x4974_ 1
     x2271 x4687 8.813968518803743e-06
     x2271 c_u_x4974_ 1
     x2272 x4687 1.762793703760748e-06
     x2272 c_u_x4974_ 1
     x2273 x4687 3.5255874075214954e-07
     x2273 c_u_x4974_ 1
     x2274 x4687 7.051174815042989e-08
     x2274 c_u_x4974_ 1
     x2275 x4687 1.4102349630085977e-08
     x2275 c_u_x4974_ 1
     x2276 x4687 1.8423847238302142e-05
     x2276 c_u_x4975_ 1
     x2276 c_u_x4976_ 1
     x2277 x4687 3.6847694476604274e-06
     x2277 c_u_x4976_ 1
     x2278 x4687 7.3695388953208526e-07
     x2278 c_u_x4976_ 1
     x2279 x4687 1.4739077790641704e-07
     x2279 c_u_x4976_ 1
     x2280 x4687 2.9478155581283402e-08
     x2280 c_u_x4976_ 1
     x2281 x4687 5.8956311162566792e-09
     x2281 c_u_x4976_ 1
     x2282 x4687 1.1791262232513355e-09
     x2282 c_u_x4976_ 1
     x2283 x4687 2.3582524465026707e-10
     x2283 c_u_x4976_ 1
     x2284 x4687 4.7165048930053396e-11
     x2284 c_u_x4976_ 1
     x2285 x4687 1.8423847238302142e-05
     x2285 c_u_x4977_ 1
     x2285 c_u_x4978_ 1
     x2286 x4687 3.6847694476604274e-06
     x2286 c_u_x4978_ 1
     x2287 x4687 7.3695388953208526e-07
     x2287 c_u_x4978_ 1
     x2288 x4687 1.4739077790641704e-07
     x2288 c_u_x4978_ 1
     x2289 x4687 2.9478155581283402e-08
     x2289 c_u_x4978_ 1
     x2290 x4687 5.8956311162566792e-09
     x2290 c_u_x4978_ 1
     x2291 x4687 1.1791262232513355e-09
     x2291 c_u_x4978_ 1
     x2292 x4687 2.3582524465026707e-10
     x2292 c_u_x4978_ 1
     x2293 x4687 1.8423847238302142e-05
     x2293 c_u_x4979_ 1
     x2293 c_u_x4980_ 1
     x2294 x4687 3.6847694476604274e-06
     x2294 c_u_x4980_ 1
     x2295 x4687 7.3695388953208526e-07
     x2295 c_u_x4980_ 1
     x2296 x4687 1.4739077790641704e-07
     x2296 c_u_x4980_ 1
     x2297 x4687 2.9478155581283402e-08
     x2297 c_u_x4980_ 1
     x2298 x4687 5.8956311162566792e-09
     x2298 c_u_x4980_ 1
     x2299 x4687 1.1791262232513355e-09
     x2299 c_u_x4980_ 1
     x2300 x4687 1.8423847238302142e-05
     x2300 c_u_x4981_ 1
     x2300 c_u_x4982_ 1
     x2301 x4687 3.6847694476604274e-06
     x2301 c_u_x4982_ 1
     x2302 x4687 7.3695388953208526e-07
     x2302 c_u_x4982_ 1
     x2303 x4687 1.4739077790641704e-07
     x2303 c_u_x4982_ 1
     x2304 x4687 2.9478155581283402e-08
     x2304 c_u_x4982_ 1
     x2305 x4687 0.0011017460648504685
     x2305 c_u_x4983_ 1
     x2305 c_u_x4984_ 1
     x2306 x4687 0.00022034921297009366
     x2306 c_u_x4984_ 1
     x2307 x4687 1.8423847238302142e-05
     x2307 c_u_x4985_ 1
     x2307 c_u_x4986_ 1
     x2308 x4687 3.6847694476604274e-06
     x2308 c_u_x4986_ 1
     x2309 x4687 0.002185068282462635
     x2309 c_u_x4987_ 1
     x2309 c_u_x4988_ 1
     x2310 x4687 0.00043701365649252688
     x2310 c_u_x4988_ 1
     x2311 x4687 8.7402731298505355e-05
     x2311 c_u_x4988_ 1
     x2312 x4687 0.0011017460648504685
     x2312 c_u_x4989_ 1
     x2312 c_u_x4990_ 1
     x2313 x4687 0.00022034921297009366
     x2313 c_u_x4990_ 1
     x2314 x4687 4.4069842594018722e-05
     x2314 c_u_x4990_ 1
     x2315 x4687 8.813968518803743e-06
     x2315 c_u_x4990_ 1
     x2316 x4687 1.762793703760748e-06
     x2316 c_u_x4990_ 1
     x2317 x4687 0.0032683905000748014
     x2317 c_u_x4991_ 1
     x2317 c_u_x4992_ 1
     x2318 x4687 0.00065367810001496017
     x2318 c_u_x4992_ 1
     x2319 x4687 0.000130735620002992
     x2319 c_u_x4992_ 1
     x2320 x4687 2.6147124000598393e-05
     x2320 c_u_x4992_ 1
     x2321 x4687 5.2294248001196777e-06
     x2321 c_u_x4992_ 1
     x2322 x4687 0.00056008495604438534
     x2322 c_u_x4993_ 1
     x2322 c_u_x4994_ 1
     x2323 x4687 0.00011201699120887704
     x2323 c_u_x4994_ 1
     x2324 x4687 2.2403398241775401e-05
     x2324 c_u_x4994_ 1
     x2325 x4687 4.4806796483550796e-06
     x2325 c_u_x4994_ 1
     x2326 x4687 0.002185068282462635
     x2326 c_u_x4995_ 1
     x2326 c_u_x4996_ 1
     x2327 x4687 0.00043701365649252688
     x2327 c_u_x4996_ 1
     x2328 x4687 8.7402731298505355e-05
     x2328 c_u_x4996_ 1
     x2329 x4687 1.748054625970107e-05
     x2329 c_u_x4996_ 1
     x2330 x4687 3.496109251940213e-06
     x2330 c_u_x4996_ 1
     x2331 x4687 6.9922185038804239e-07
     x2331 c_u_x4996_ 1
     x2332 x4687 0.001643407173656552
     x2332 c_u_x4997_ 1
     x2332 c_u_x4998_ 1
     x2333 x4687 0.0003286814347313103
     x2333 c_u_x4998_ 1
     x2334 x4687 6.5736286946262048e-05
     x2334 c_u_x4998_ 1
     x2335 x4687 1.3147257389252408e-05
     x2335 c_u_x4998_ 1
     x2336 x4687 2.6294514778504808e-06
     x2336 c_u_x4998_ 1
     x2337 x4687 5.2589029557009602e-07
     x2337 c_u_x4998_ 1
     x2338 x4687 0.00056008495604438534
     x2338 c_u_x4999_ 1
     x2338 c_u_x5000_ 1
     x2339 x4687 0.00011201699120887704
     x2339 c_u_x5000_ 1
     x2340 x4687 2.2403398241775401e-05
     x2340 c_u_x5000_ 1
     x2341 x4687 4.4806796483550796e-06
     x2341 c_u_x5000_ 1
     x2342 x4687 8.9613592967101577e-07
     x2342 c_u_x5000_ 1
     x2343 x4687 1.7922718593420312e-07
     x2343 c_u_x5000_ 1
     x2344 x4687 0.00043701365649252699
     x2344 c_u_x5001_ 1
     x2345 x4687 8.7402731298505382e-05
     x2345 c_u_x5001_ 1
     x2346 x4687 1.748054625970107e-05
     x2346 c_u_x5001_ 1
     x2347 x4687 3.4961092519402138e-06
     x2347 c_u_x5001_ 1
     x2348 x4687 6.992218503880426e-07
     x2348 c_u_x5001_ 1
     x2349 x4687 1.3984437007760848e-07
     x2349 c_u_x5001_ 1
     x2350 x4687 0.001643407173656552
     x2350 c_u_x5002_ 1
     x2351 x4687 0.0003286814347313103
     x2351 c_u_x5002_ 1
     x2352 x4687 6.5736286946262048e-05
     x2352 c_u_x5002_ 1
     x2353 x4687 1.3147257389252408e-05
     x2353 c_u_x5002_ 1
     x2354 x4687 2.6294514778504808e-06
     x2354 c_u_x5002_ 1
     x2355 x4687 5.2589029557009602e-07
     x2355 c_u_x5002_ 1
     x2356 x4687 0.002185068282462635
     x2356 c_u_x5003_ 1
     x2356 c_u_x5004_ 1
     x2357 x4687 0.00043701365649252688
     x2357 c_u_x5004_ 1
     x2358 x4687 8.7402731298505355e-05
     x2358 c_u_x5004_ 1
     x2359 x4687 1.748054625970107e-05
     x2359 c_u_x5004_ 1
     x2360 x4687 3.496109251940213e-06
     x2360 c_u_x5004_ 1
     x2361 x4687 6.9922185038804239e-07
     x2361 c_u_x5004_ 1
     x2362 x4687 0.0011017460648504685
     x2362 c_u_x5005_ 1
     x2362 c_u_x5006_ 1
     x2363 x4687 0.00022034921297009366
     x2363 c_u_x5006_ 1
     x2364 x4687 4.4069842594018722e-05
     x2364 c_u_x5006_ 1
     x2365 x4687 8.813968518803743e-06
     x2365 c_u_x5006_ 1
     x2366 x4687 1.762793703760748e-06
     x2366 c_u_x5006_ 1
     x2367 x4687 3.5255874075214954e-07
     x2367 c_u_x5006_ 1
     x2368 x4687 0.001643407173656552
     x2368 c_u_x5007_ 1
     x2368 c_u_x5008_ 1
     x2369 x4687 0.0003286814347313103
     x2369 c_u_x5008_ 1
     x2370 x4687 6.5736286946262048e-05
     x2370 c_u_x5008_ 1
     x2371 x4687 1.3147257389252408e-05
     x2371 c_u_x5008_ 1
     x2372 x4687 2.6294514778504808e-06
     x2372 c_u_x5008_ 1
     x2373 x4687 5.2589029557009602e-07
     x2373 c_u_x5008_ 1
     x2374 x4687 1.0517805911401919e-07
     x2374 c_u_x5008_ 1
     x2375 x4687 1.8423847238302142e-05
     x2375 c_u_x5009_ 1
     x2375 c_u_x5010_ 1
     x2376 x4687 3.6847694476604274e-06
     x2376 c_u_x5010_ 1
     x2377 x4687 7.3695388953208526e-07
     x2377 c_u_x5010_ 1
     x2378 x4687 1.4739077790641704e-07
     x2378 c_u_x5010_ 1
     x2379 x4687 2.9478155581283402e-08
     x2379 c_u_x5010_ 1
     x2380 x4687 5.8956311162566792e-09
     x2380 c_u_x5010_ 1
     x2381 x4687 1.1791262232513355e-09
     x2381 c_u_x5010_ 1
     x2382 x4687 1.8423847238302142e-05
     x2382 c_u_x5011_ 1
     x2382 c_u_x5012_ 1
     x2383 x4687 3.6847694476604274e-06
     x2383 c_u_x5012_ 1
     x2384 x4687 7.3695388953208526e-07
     x2384 c_u_x5012_ 1
     x2385 x4687 1.4739077790641704e-07
     x2385 c_u_x5012_ 1
     x2386 x4687 2.9478155581283402e-08
     x2386 c_u_x5012_ 1
     x2387 x4687 1.8423847238302142e-05
     x2387 c_u_x5013_ 1
     x2387 c_u_x5014_ 1
     x2388 x4687 3.6847694476604274e-06
     x2388 c_u_x5014_ 1
     x2389 x4687 7.3695388953208526e-07
     x2389 c_u_x5014_ 1
     x2390 x4687 1.8423847238302142e-05
     x2390 c_u_x5015_ 1
     x2390 c_u_x5016_ 1
     x2391 x4687 3.6847694476604274e-06
     x2391 c_u_x5016_ 1
     x2392 x4687 0.0011017460648504685
     x2392 c_u_x5017_ 1
     x2392 c_u_x5018_ 1
     x2393 x4687 0.00022034921297009366
     x2393 c_u_x5018_ 1
     x2394 x4687 0.0011017460648504685
     x2394 c_u_x5019_ 1
     x2394 c_u_x5020_ 1
     x2395 x4687 0.00022034921297009366
     x2395 c_u_x5020_ 1
     x2396 x4687 0.001643407173656552
     x2396 c_u_x5021_ 1
     x2396 c_u_x5022_ 1
     x2397 x4687 0.0003286814347313103
     x2397 c_u_x5022_ 1
     x2398 x4687 6.5736286946262048e-05
     x2398 c_u_x5022_ 1
     x2399 x4687 0.00032868143473131035
     x2399 c_u_x5023_ 1
     x2399 c_u_x5024_ 1
     x2400 x4687 6.5736286946262062e-05
     x2400 c_u_x5024_ 1
     x2401 x4687 1.3147257389252408e-05
     x2401 c_u_x5024_ 1
     x2402 x4687 2.6294514778504813e-06
     x2402 c_u_x5024_ 1
     x2403 x4687 5.2589029557009612e-07
     x2403 c_u_x5024_ 1
     x2404 x4687 1.0517805911401919e-07
     x2404 c_u_x5024_ 1
     x2405 x4687 0.00056008495604438534
     x2405 c_u_x5025_ 1
     x2405 c_u_x5026_ 1
     x2406 x4687 0.00011201699120887704
     x2406 c_u_x5026_ 1
     x2407 x4687 2.2403398241775401e-05
     x2407 c_u_x5026_ 1
     x2408 x4687 4.4806796483550796e-06
     x2408 c_u_x5026_ 1
     x2409 x4687 8.9613592967101577e-07
     x2409 c_u_x5026_ 1
     x2410 x4687 1.7922718593420312e-07
     x2410 c_u_x5026_ 1
     x2411 x4687 0.001643407173656552
     x2411 c_u_x5027_ 1
     x2411 c_u_x5028_ 1
     x2412 x4687 0.0003286814347313103
     x2412 c_u_x5028_ 1
     x2413 x4687 6.5736286946262048e-05
     x2413 c_u_x5028_ 1
     x2414 x4687 1.3147257389252408e-05
     x2414 c_u_x5028_ 1
     x2415 x4687 2.6294514778504808e-06
     x2415 c_u_x5028_ 1
     x2416 x4687 5.2589029557009602e-07
     x2416 c_u_x5028_ 1
     x2417 x4687 1.0517805911401919e-07
     x2417 c_u_x5028_ 1
     x2418 x4687 0.0010870069870598266
     x2418 c_u_x5029_ 1
     x2418 c_u_x5030_ 1
     x2419 x4687 0.00021740139741196528
     x2419 c_u_x5030_ 1
     x2420 x4687 4.3480279482393043e-05
     x2420 c_u_x5030_ 1
     x2421 x4687 8.6960558964786072e-06
     x2421 c_u_x5030_ 1
     x2422 x4687 1.739211179295721e-06
     x2422 c_u_x5030_ 1
     x2423 x4687 3.4784223585914412e-07
     x2423 c_u_x5030_ 1
     x2424 x4687 6.9568447171828811e-08
     x2424 c_u_x5030_ 1
     x2425 x4687 0.0017517393954177684
     x2425 c_u_x5031_ 1
     x2425 c_u_x5032_ 1
     x2426 x4687 0.0003503478790835536
     x2426 c_u_x5032_ 1
     x2427 x4687 7.0069575816710702e-05
     x2427 c_u_x5032_ 1
     x2428 x4687 1.4013915163342138e-05
     x2428 c_u_x5032_ 1
     x2429 x4687 2.8027830326684271e-06
     x2429 c_u_x5032_ 1
     x2430 x4687 0.00056008495604438534
     x2430 c_u_x5033_ 1
     x2430 c_u_x5034_ 1
     x2431 x4687 0.00011201699120887704
     x2431 c_u_x5034_ 1
     x2432 x4687 2.2403398241775401e-05
     x2432 c_u_x5034_ 1
     x2433 x4687 4.4806796483550796e-06
     x2433 c_u_x5034_ 1
     x2434 x4687 8.9613592967101577e-07
     x2434 c_u_x5034_ 1
     x2435 x4687 0.001643407173656552
     x2435 c_u_x5035_ 1
     x2435 c_u_x5036_ 1
     x2436 x4687 0.0003286814347313103
     x2436 c_u_x5036_ 1
     x2437 x4687 6.5736286946262048e-05
     x2437 c_u_x5036_ 1
     x2438 x4687 1.3147257389252408e-05
     x2438 c_u_x5036_ 1
     x2439 x4687 2.6294514778504808e-06
     x2439 c_u_x5036_ 1
     x2440 x4687 5.2589029557009602e-07
     x2440 c_u_x5036_ 1
     x2441 x4687 1.0517805911401919e-07
     x2441 c_u_x5036_ 1
     x2442 x4687 1.8423847238302142e-05
     x2442 c_u_x5037_ 1
     x2442 c_u_x5038_ 1
     x2443 x4687 3.6847694476604274e-06
     x2443 c_u_x5038_ 1
     x2444 x4687 7.3695388953208526e-07
     x2444 c_u_x5038_ 1
     x2445 x4687 1.4739077790641704e-07
     x2445 c_u_x5038_ 1
     x2446 x4687 2.9478155581283402e-08
     x2446 c_u_x5038_ 1
     x2447 x4687 5.8956311162566792e-09
     x2447 c_u_x5038_ 1
     x2448 x4687 1.1791262232513355e-09
     x2448 c_u_x5038_ 1
     x2449 x4687 0.0011017460648504685
     x2449 c_u_x5039_ 1
     x2449 c_u_x5040_ 1
     x2450 x4687 0.00022034921297009366
     x2450 c_u_x5040_ 1
     x2451 x4687 4.4069842594018722e-05
     x2451 c_u_x5040_ 1
     x2452 x4687 8.813968518803743e-06
     x2452 c_u_x5040_ 1
     x2453 x4687 1.762793703760748e-06
     x2453 c_u_x5040_ 1
     x2454 x4687 3.5255874075214954e-07
     x2454 c_u_x5040_ 1
     x2455 x4687 1.8423847238302142e-05
     x2455 c_u_x5041_ 1
     x2455 c_u_x5042_ 1
     x2456 x4687 3.6847694476604274e-06
     x2456 c_u_x5042_ 1
     x2457 x4687 7.3695388953208526e-07
     x2457 c_u_x5042_ 1
     x2458 x4687 1.4739077790641704e-07
     x2458 c_u_x5042_ 1
     x2459 x4687 2.9478155581283402e-08
     x2459 c_u_x5042_ 1
     x2460 x4687 5.8956311162566792e-09
     x2460 c_u_x5042_ 1
     x2461 x4687 1.8423847238302142e-05
     x2461 c_u_x5043_ 1
     x2461 c_u_x5044_ 1
     x2462 x4687 3.6847694476604274e-06
     x2462 c_u_x5044_ 1
     x2463 x4687 7.3695388953208526e-07
     x2463 c_u_x5044_ 1
     x2464 x4687 0.00056008495604438534
     x2464 c_u_x5045_ 1
     x2464 c_u_x5046_ 1
     x2465 x4687 0.00011201699120887704
     x2465 c_u_x5046_ 1
     x2466 x4687 1.8423847238302142e-05
     x2466 c_u_x5047_ 1
     x2466 c_u_x5048_ 1
     x2467 x4687 3.6847694476604274e-06
     x2467 c_u_x5048_ 1
     x2468 x4687 7.3695388953208526e-07
     x2468 c_u_x5048_ 1
     x2469 x4687 1.4739077790641704e-07
     x2469 c_u_x5048_ 1
     x2470 x4687 0.00056008495604438534
     x2470 c_u_x5049_ 1
     x2470 c_u_x5050_ 1
     x2471 x4687 0.00011201699120887704
     x2471 c_u_x5050_ 1
     x2472 x4687 2.2403398241775401e-05
     x2472 c_u_x5050_ 1
     x2473 x4687 4.4806796483550796e-06
     x2473 c_u_x5050_ 1
     x2474 x4687 8.9613592967101577e-07
     x2474 c_u_x5050_ 1
     x2475 x4687 1.7922718593420312e-07
     x2475 c_u_x5050_ 1
     x2476 x4687 0.0011017460648504685
     x2476 c_u_x5051_ 1
     x2476 c_u_x5052_ 1
     x2477 x4687 0.00022034921297009366
     x2477 c_u_x5052_ 1
     x2478 x4687 4.4069842594018722e-05
     x2478 c_u_x5052_ 1
     x2479 x4687 8.813968518803743e-06
     x2479 c_u_x5052_ 1
     x2480 x4687 1.762793703760748e-06
     x2480 c_u_x5052_ 1
     x2481 x4687 3.5255874075214954e-07
     x2481 c_u_x5052_ 1
     x2482 x4687 0.00056008495604438534
     x2482 c_u_x5053_ 1
     x2482 c_u_x5054_ 1
     x2483 x4687 0.00011201699120887704
     x2483 c_u_x5054_ 1
     x2484 x4687 2.2403398241775401e-05
     x2484 c_u_x5054_ 1
     x2485 x4687 4.4806796483550796e-06
     x2485 c_u_x5054_ 1
     x2486 x4687 8.9613592967101577e-07
     x2486 c_u_x5054_ 1
     x2487 x4687 0.0032683905000748014
     x2487 c_u_x5055_ 1
     x2487 c_u_x5056_ 1
     x2488 x4687 0.00065367810001496017
     x2488 c_u_x5056_ 1
     x2489 x4687 0.000130735620002992
     x2489 c_u_x5056_ 1
     x2490 x4687 2.6147124000598393e-05
     x2490 c_u_x5056_ 1
     x2491 x4687 5.2294248001196777e-06
     x2491 c_u_x5056_ 1
     x2492 x4687 1.0458849600239353e-06
     x2492 c_u_x5056_ 1
     x2493 x4687 0.001643407173656552
     x2493 c_u_x5057_ 1
     x2493 c_u_x5058_ 1
     x2494 x4687 0.0003286814347313103
     x2494 c_u_x5058_ 1
     x2495 x4687 6.5736286946262048e-05
     x2495 c_u_x5058_ 1
     x2496 x4687 1.3147257389252408e-05
     x2496 c_u_x5058_ 1
     x2497 x4687 2.6294514778504808e-06
     x2497 c_u_x5058_ 1
     x2498 x4687 0.001643407173656552
     x2498 c_u_x5059_ 1
     x2498 c_u_x5060_ 1
     x2499 x4687 0.0003286814347313103
     x2499 c_u_x5060_ 1
     x2500 x4687 6.5736286946262048e-05
     x2500 c_u_x5060_ 1
     x2501 x4687 1.3147257389252408e-05
     x2501 c_u_x5060_ 1
     x2502 x4687 2.6294514778504808e-06
     x2502 c_u_x5060_ 1
     x2503 x4687 0.001643407173656552
     x2503 c_u_x5061_ 1
     x2503 c_u_x5062_ 1
     x2504 x4687 0.0003286814347313103
     x2504 c_u_x5062_ 1
     x2505 x4687 6.5736286946262048e-05
     x2505 c_u_x5062_ 1
     x2506 x4687 1.3147257389252408e-05
     x2506 c_u_x5062_ 1
     x2507 x4687 2.6294514778504808e-06
     x2507 c_u_x5062_ 1
     x2508 x4687 5.2589029557009602e-07
     x2508 c_u_x5062_ 1
     x2509 x4687 1.8423847238302142e-05
     x2509 c_u_x5063_ 1
     x2509 c_u_x5064_ 1
     x2510 x4687 3.6847694476604274e-06
     x2510 c_u_x5064_ 1
     x2511 x4687 7.3695388953208526e-07
     x2511 c_u_x5064_ 1
     x2512 x4687 1.4739077790641704e-07
     x2512 c_u_x5064_ 1
     x2513 x4687 2.9478155581283402e-08
     x2513 c_u_x5064_ 1
     x2514 x4687 0.00056008495604438534
     x2514 c_u_x5065_ 1
     x2514 c_u_x5066_ 1
     x2515 x4687 0.00011201699120887704
     x2515 c_u_x5066_ 1
     x2516 x4687 2.2403398241775401e-05
     x2516 c_u_x5066_ 1
     x2517 x4687 4.4806796483550796e-06
     x2517 c_u_x5066_ 1
     x2518 x4687 8.9613592967101577e-07
     x2518 c_u_x5066_ 1
     x2519 x4687 1.7922718593420312e-07
     x2519 c_u_x5066_ 1
     x2520 x4687 1.8423847238302142e-05
     x2520 c_u_x5067_ 1
     x2520 c_u_x5068_ 1
     x2521 x4687 3.6847694476604274e-06
     x2521 c_u_x5068_ 1
     x2522 x4687 7.3695388953208526e-07
     x2522 c_u_x5068_ 1
     x2523 x4687 1.4739077790641704e-07
     x2523 c_u_x5068_ 1
     x2524 x4687 2.9478155581283402e-08
     x2524 c_u_x5068_ 1
     x2525 x4687 5.8956311162566792e-09
     x2525 c_u_x5068_ 1
     x2526 x4687 1.8423847238302142e-05
     x2526 c_u_x5069_ 1
     x2526 c_u_x5070_ 1
     x2527 x4687 3.6847694476604274e-06
     x2527 c_u_x5070_ 1
     x2528 x4687 7.3695388953208526e-07
     x2528 c_u_x5070_ 1
     x2529 x4687 1.4739077790641704e-07
     x2529 c_u_x5070_ 1
     x2530 x4687 2.9478155581283402e-08
     x2530 c_u_x5070_ 1
     x2531 x4687 1.8423847238302142e-05
     x2531 c_u_x5071_ 1
     x2531 c_u_x5072_ 1
     x2532 x4687 3.6847694476604274e-06
     x2532 c_u_x5072_ 1
     x2533 x4687 7.3695388953208526e-07
     x2533 c_u_x5072_ 1
     x2534 x4687 1.8423847238302142e-05
     x2534 c_u_x5073_ 1
     x2534 c_u_x5074_ 1
     x2535 x4687 3.6847694476604274e-06
     x2535 c_u_x5074_ 1
     x2536 x4687 0.00056008495604438534
     x2536 c_u_x5075_ 1
     x2536 c_u_x5076_ 1
     x2537 x4687 0.00011201699120887704
     x2537 c_u_x5076_ 1
     x2538 x4687 0.00056008495604438534
     x2538 c_u_x5077_ 1
     x2538 c_u_x5078_ 1
     x2539 x4687 0.00011201699120887704
     x2539 c_u_x5078_ 1
     x2540 x4687 2.2403398241775401e-05
     x2540 c_u_x5078_ 1
     x2541 x4687 0.0011017460648504685
     x2541 c_u_x5079_ 1
     x2541 c_u_x5080_ 1
     x2542 x4687 0.00022034921297009366
     x2542 c_u_x5080_ 1
     x2543 x4687 4.4069842594018722e-05
     x2543 c_u_x5080_ 1
     x2544 x4687 8.813968518803743e-06
     x2544 c_u_x5080_ 1
     x2545 x4687 1.762793703760748e-06
     x2545 c_u_x5080_ 1
     x2546 x4687 0.001643407173656552
     x2546 c_u_x5081_ 1
     x2546 c_u_x5082_ 1
     x2547 x4687 0.0003286814347313103
     x2547 c_u_x5082_ 1
     x2548 x4687 6.5736286946262048e-05
     x2548 c_u_x5082_ 1
     x2549 x4687 1.3147257389252408e-05
     x2549 c_u_x5082_ 1
     x2550 x4687 2.6294514778504808e-06
     x2550 c_u_x5082_ 1
     x2551 x4687 0.001643407173656552
     x2551 c_u_x5083_ 1
     x2551 c_u_x5084_ 1
     x2552 x4687 0.0003286814347313103
     x2552 c_u_x5084_ 1
     x2553 x4687 6.5736286946262048e-05
     x2553 c_u_x5084_ 1
     x2554 x4687 1.3147257389252408e-05
     x2554 c_u_x5084_ 1
     x2555 x4687 2.6294514778504808e-06
     x2555 c_u_x5084_ 1
     x2556 x4687 0.00056008495604438534
     x2556 c_u_x5085_ 1
     x2556 c_u_x5086_ 1
     x2557 x4687 0.00011201699120887704
     x2557 c_u_x5086_ 1
     x2558 x4687 2.2403398241775401e-05
     x2558 c_u_x5086_ 1
     x2559 x4687 4.4806796483550796e-06
     x2559 c_u_x5086_ 1
     x2560 x4687 8.9613592967101577e-07
     x2560 c_u_x5086_ 1
     x2561 x4687 0.001643407173656552
     x2561 c_u_x5087_ 1
     x2561 c_u_x5088_ 1
     x2562 x4687 0.0003286814347313103
     x2562 c_u_x5088_ 1
     x2563 x4687 6.5736286946262048e-05
     x2563 c_u_x5088_ 1
     x2564 x4687 1.3147257389252408e-05
     x2564 c_u_x5088_ 1
     x2565 x4687 0.00056008495604438534
     x2565 c_u_x5089_ 1
     x2565 c_u_x5090_ 1
     x2566 x4687 0.00011201699120887704
     x2566 c_u_x5090_ 1
     x2567 x4687 2.2403398241775401e-05
     x2567 c_u_x5090_ 1
     x2568 x4687 4.4806796483550796e-06
     x2568 c_u_x5090_ 1
     x2569 x4687 1.8423847238302142e-05
     x2569 c_u_x5091_ 1
     x2569 c_u_x5092_ 1
     x2570 x4687 3.6847694476604274e-06
     x2570 c_u_x5092_ 1
     x2571 x4687 7.3695388953208526e-07
     x2571 c_u_x5092_ 1
     x2572 x4687 1.4739077790641704e-07
     x2572 c_u_x5092_ 1
     x2573 x4687 2.9478155581283402e-08
     x2573 c_u_x5092_ 1
     x2574 x4687 1.8423847238302142e-05
     x2574 c_u_x5093_ 1
     x2574 c_u_x5094_ 1
     x2575 x4687 3.6847694476604274e-06
     x2575 c_u_x5094_ 1
     x2576 x4687 7.3695388953208526e-07
     x2576 c_u_x5094_ 1
     x2577 x4687 1.4739077790641704e-07
     x2577 c_u_x5094_ 1
     x2578 x4687 2.9478155581283402e-08
     x2578 c_u_x5094_ 1
     x2579 x4687 0.00056008495604438534
     x2579 c_u_x5095_ 1
     x2579 c_u_x5096_ 1
     x2580 x4687 0.00011201699120887704
     x2580 c_u_x5096_ 1
     x2581 x4687 2.2403398241775401e-05
     x2581 c_u_x5096_ 1
     x2582 x4687 4.4806796483550796e-06
     x2582 c_u_x5096_ 1
     x2583 x4687 8.9613592967101577e-07
     x2583 c_u_x5096_ 1
     x2584 x4687 1.8423847238302142e-05
     x2584 c_u_x5097_ 1
     x2584 c_u_x5098_ 1
     x2585 x4687 3.6847694476604274e-06
     x2585 c_u_x5098_ 1
     x2586 x4687 7.3695388953208526e-07
     x2586 c_u_x5098_ 1
     x2587 x4687 1.4739077790641704e-07
     x2587 c_u_x5098_ 1
     x2588 x4687 2.9478155581283402e-08
     x2588 c_u_x5098_ 1
     x2589 x4687 5.8956311162566792e-09
     x2589 c_u_x5098_ 1
     x2590 x4687 0.00056008495604438534
     x2590 c_u_x5099_ 1
     x2590 c_u_x5100_ 1
     x2591 x4687 0.00011201699120887704
     x2591 c_u_x5100_ 1
     x2592 x4687 2.2403398241775401e-05
     x2592 c_u_x5100_ 1
     x2593 x4687 4.4806796483550796e-06
     x2593 c_u_x5100_ 1
     x2594 x4687 8.9613592967101577e-07
     x2594 c_u_x5100_ 1
     x2595 x4687 1.8423847238302142e-05
     x2595 c_u_x5101_ 1
     x2595 c_u_x5102_ 1
     x2596 x4687 3.6847694476604274e-06
     x2596 c_u_x5102_ 1
     x2597 x4687 7.3695388953208526e-07
     x2597 c_u_x5102_ 1
     x2598 x4687 1.4739077790641704e-07
     x2598 c_u_x5102_ 1
     x2599 x4687 1.8423847238302142e-05
     x2599 c_u_x5103_ 1
     x2599 c_u_x5104_ 1
     x2600 x4687 3.6847694476604274e-06
     x2600 c_u_x5104_ 1
     x2601 x4687 7.3695388953208526e-07
     x2601 c_u_x5104_ 1
     x2602 x4687 1.4739077790641704e-07
     x2602 c_u_x5104_ 1
     x2603 x4687 1.8423847238302142e-05
     x2603 c_u_x5105_ 1
     x2603 c_u_x5106_ 1
     x2604 x4687 3.6847694476604274e-06
     x2604 c_u_x5106_ 1
     x2605 x4687 7.3695388953208526e-07
     x2605 c_u_x5106_ 1
     x2606 x4687 0.0011017460648504685
     x2606 c_u_x5107_ 1
     x2606 c_u_x5108_ 1
     x2607 x4687 0.00022034921297009366
     x2607 c_u_x5108_ 1
     x2608 x4687 0.00056008495604438534
     x2608 c_u_x5109_ 1
     x2608 c_u_x5110_ 1
     x2609 x4687 0.00011201699120887704
     x2609 c_u_x5110_ 1
     x2610 x4687 2.2403398241775401e-05
     x2610 c_u_x5110_ 1
     x2611 x4687 1.8423847238302142e-05
     x2611 c_u_x5111_ 1
     x2611 c_u_x5112_ 1
     x2612 x4687 3.6847694476604274e-06
     x2612 c_u_x5112_ 1
     x2613 x4687 7.3695388953208526e-07
     x2613 c_u_x5112_ 1
     x2614 x4687 1.4739077790641704e-07
     x2614 c_u_x5112_ 1
     x2615 x4687 0.00056008495604438534
     x2615 c_u_x5113_ 1
     x2615 c_u_x5114_ 1
     x2616 x4687 0.00011201699120887704
     x2616 c_u_x5114_ 1
     x2617 x4687 2.2403398241775401e-05
     x2617 c_u_x5114_ 1
     x2618 x4687 4.4806796483550796e-06
     x2618 c_u_x5114_ 1
     x2619 x4687 0.0011017460648504685
     x2619 c_u_x5115_ 1
     x2619 c_u_x5116_ 1
     x2620 x4687 0.00022034921297009366
     x2620 c_u_x5116_ 1
     x2621 x4687 4.4069842594018722e-05
     x2621 c_u_x5116_ 1
     x2622 x4687 8.813968518803743e-06
     x2622 c_u_x5116_ 1
     x2623 x4687 0.001643407173656552
     x2623 c_u_x5117_ 1
     x2623 c_u_x5118_ 1
     x2624 x4687 0.0003286814347313103
     x2624 c_u_x5118_ 1
     x2625 x4687 6.5736286946262048e-05
     x2625 c_u_x5118_ 1
     x2626 x4687 1.3147257389252408e-05
     x2626 c_u_x5118_ 1
     x2627 x4687 0.00056008495604438534
     x2627 c_u_x5119_ 1
     x2627 c_u_x5120_ 1
     x2628 x4687 0.00011201699120887704
     x2628 c_u_x5120_ 1
     x2629 x4687 2.2403398241775401e-05
     x2629 c_u_x5120_ 1
     x2630 x4687 1.8423847238302142e-05
     x2630 c_u_x5121_ 1
     x2630 c_u_x5122_ 1
     x2631 x4687 3.6847694476604274e-06
     x2631 c_u_x5122_ 1
     x2632 x4687 7.3695388953208526e-07
     x2632 c_u_x5122_ 1
     x2633 x4687 1.8423847238302142e-05
     x2633 c_u_x5123_ 1
     x2633 c_u_x5124_ 1
     x2634 x4687 3.6847694476604274e-06
     x2634 c_u_x5124_ 1
     x2635 x4687 7.3695388953208526e-07
     x2635 c_u_x5124_ 1
     x2636 x4687 1.4739077790641704e-07
     x2636 c_u_x5124_ 1
     x2637 x4687 1.8423847238302142e-05
     x2637 c_u_x5125_ 1
     x2637 c_u_x5126_ 1
     x2638 x4687 3.6847694476604274e-06
     x2638 c_u_x5126_ 1
     x2639 x4687 7.3695388953208526e-07
     x2639 c_u_x5126_ 1
     x2640 x4687 1.4739077790641704e-07
     x2640 c_u_x5126_ 1
     x2641 x4687 1.8423847238302142e-05
     x2641 c_u_x5127_ 1
     x2641 c_u_x5128_ 1
     x2642 x4687 3.6847694476604274e-06
     x2642 c_u_x5128_ 1
     x2643 x4687 7.3695388953208526e-07
     x2643 c_u_x5128_ 1
     x2644 x4687 1.4739077790641704e-07
     x2644 c_u_x5128_ 1
     x2645 x4687 1.8423847238302142e-05
     x2645 c_u_x5129_ 1
     x2645 c_u_x5130_ 1
     x2646 x4687 3.6847694476604274e-06
     x2646 c_u_x5130_ 1
     x2647 x4687 7.3695388953208526e-07
     x2647 c_u_x5130_ 1
     x2648 x4687 1.4739077790641704e-07
     x2648 c_u_x5130_ 1
     x2649 x4687 2.9478155581283402e-08
     x2649 c_u_x5130_ 1
     x2650 x4687 1.8423847238302142e-05
     x2650 c_u_x5131_ 1
     x2650 c_u_x5132_ 1
     x2651 x4687 3.6847694476604274e-06
     x2651 c_u_x5132_ 1
     x2652 x4687 7.3695388953208526e-07
     x2652 c_u_x5132_ 1
     x2653 x4687 1.4739077790641704e-07
     x2653 c_u_x5132_ 1
     x2654 x4687 2.9478155581283402e-08
     x2654 c_u_x5132_ 1
     x2655 x4687 1.8423847238302142e-05
     x2655 c_u_x5133_ 1
     x2655 c_u_x5134_ 1
     x2656 x4687 3.6847694476604274e-06
     x2656 c_u_x5134_ 1
     x2657 x4687 7.3695388953208526e-07
     x2657 c_u_x5134_ 1
     x2658 x4687 1.4739077790641704e-07
     x2658 c_u_x5134_ 1
     x2659 x4687 2.9478155581283402e-08
     x2659 c_u_x5134_ 1
     x2660 x4687 1.8423847238302142e-05
     x2660 c_u_x5135_ 1
     x2660 c_u_x5136_ 1
     x2661 x4687 3.6847694476604274e-06
     x2661 c_u_x5136_ 1
     x2662 x4687 7.3695388953208526e-07
     x2662 c_u_x5136_ 1
     x2663 x4687 1.4739077790641704e-07
     x2663 c_u_x5136_ 1
     x2664 x4687 2.9478155581283402e-08
     x2664 c_u_x5136_ 1
     x2665 x4687 1.8423847238302142e-05
     x2665 c_u_x5137_ 1
     x2665 c_u_x5138_ 1
     x2666 x4687 3.6847694476604274e-06
     x2666 c_u_x5138_ 1
     x2667 x4687 7.3695388953208526e-07
     x2667 c_u_x5138_ 1
     x2668 x4687 1.4739077790641704e-07
     x2668 c_u_x5138_ 1
     x2669 x4687 1.8423847238302142e-05
     x2669 c_u_x5139_ 1
     x2669 c_u_x5140_ 1
     x2670 x4687 3.6847694476604274e-06
     x2670 c_u_x5140_ 1
     x2671 x4687 7.3695388953208526e-07
     x2671 c_u_x5140_ 1
     x2672 x4687 1.4739077790641704e-07
     x2672 c_u_x5140_ 1
     x2673 x4687 1.8423847238302142e-05
     x2673 c_u_x5141_ 1
     x2673 c_u_x5142_ 1
     x2674 x4687 3.6847694476604274e-06
     x2674 c_u_x5142_ 1
     x2675 x4687 7.3695388953208526e-07
     x2675 c_u_x5142_ 1
     x2676 x4687 1.8423847238302142e-05
     x2676 c_u_x5143_ 1
     x2676 c_u_x5144_ 1
     x2677 x4687 3.6847694476604274e-06
     x2677 c_u_x5144_ 1
     x2678 x4687 1.8423847238302142e-05
     x2678 c_u_x5145_ 1
     x2678 c_u_x5146_ 1
     x2679 x4687 3.6847694476604274e-06
     x2679 c_u_x5146_ 1
     x2680 x4687 1.8423847238302142e-05
     x2680 c_u_x5147_ 1
     x2680 c_u_x5148_ 1
     x2681 x4687 3.6847694476604274e-06
     x2681 c_u_x5148_ 1
     x2682 x4687 7.3695388953208526e-07
     x2682 c_u_x5148_ 1
     x2683 x4687 1.8423847238302142e-05
     x2683 c_u_x5149_ 1
     x2683 c_u_x5150_ 1
     x2684 x4687 3.6847694476604274e-06
     x2684 c_u_x5150_ 1
     x2685 x4687 7.3695388953208526e-07
     x2685 c_u_x5150_ 1
     x2686 x4687 0.0011017460648504685
     x2686 c_u_x5151_ 1
     x2686 c_u_x5152_ 1
     x2687 x4687 0.00022034921297009366
     x2687 c_u_x5152_ 1
     x2688 x4687 4.4069842594018722e-05
     x2688 c_u_x5152_ 1
     x2689 x4687 8.813968518803743e-06
     x2689 c_u_x5152_ 1
     x2690 x4687 0.00056008495604438534
     x2690 c_u_x5153_ 1
     x2690 c_u_x5154_ 1
     x2691 x4687 0.00011201699120887704
     x2691 c_u_x5154_ 1
     x2692 x4687 2.2403398241775401e-05
     x2692 c_u_x5154_ 1
     x2693 x4687 1.8423847238302142e-05
     x2693 c_u_x5155_ 1
     x2693 c_u_x5156_ 1
     x2694 x4687 3.6847694476604274e-06
     x2694 c_u_x5156_ 1
     x2695 x4687 7.3695388953208526e-07
     x2695 c_u_x5156_ 1
     x2696 x4687 1.8423847238302142e-05
     x2696 c_u_x5157_ 1
     x2696 c_u_x5158_ 1
     x2697 x4687 3.6847694476604274e-06
     x2697 c_u_x5158_ 1
     x2698 x4687 7.3695388953208526e-07
     x2698 c_u_x5158_ 1
     x2699 x4687 1.8423847238302142e-05
     x2699 c_u_x5159_ 1
     x2699 c_u_x5160_ 1
     x2700 x4687 3.6847694476604274e-06
     x2700 c_u_x5160_ 1
     x2701 x4687 7.3695388953208526e-07
     x2701 c_u_x5160_ 1
     x2702 x4687 0.00056008495604438534
     x2702 c_u_x5161_ 1
     x2702 c_u_x5162_ 1
     x2703 x4687 0.00011201699120887704
     x2703 c_u_x5162_ 1
     x2704 x4687 2.2403398241775401e-05
     x2704 c_u_x5162_ 1
     x2705 x4687 4.4806796483550796e-06
     x2705 c_u_x5162_ 1
     x2706 x4687 1.8423847238302142e-05
     x2706 c_u_x5163_ 1
     x2706 c_u_x5164_ 1
     x2707 x4687 3.6847694476604274e-06
     x2707 c_u_x5164_ 1
     x2708 x4687 7.3695388953208526e-07
     x2708 c_u_x5164_ 1
     x2709 x4687 1.8423847238302142e-05
     x2709 c_u_x5165_ 1
     x2709 c_u_x5166_ 1
     x2710 x4687 3.6847694476604274e-06
     x2710 c_u_x5166_ 1
     x2711 x4687 7.3695388953208526e-07
     x2711 c_u_x5166_ 1
     x2712 x4687 1.4739077790641704e-07
     x2712 c_u_x5166_ 1
     x2713 x4687 1.8423847238302142e-05
     x2713 c_u_x5167_ 1
     x2713 c_u_x5168_ 1
     x2714 x4687 3.6847694476604274e-06
     x2714 c_u_x5168_ 1
     x2715 x4687 7.3695388953208526e-07
     x2715 c_u_x5168_ 1
     x2716 x4687 1.4739077790641704e-07
     x2716 c_u_x5168_ 1
     x2717 x4687 2.9478155581283402e-08
     x2717 c_u_x5168_ 1
     x2718 x4687 1.8423847238302142e-05
     x2718 c_u_x5169_ 1
     x2718 c_u_x5170_ 1
     x2719 x4687 3.6847694476604274e-06
     x2719 c_u_x5170_ 1
     x2720 x4687 7.3695388953208526e-07
     x2720 c_u_x5170_ 1
     x2721 x4687 1.4739077790641704e-07
     x2721 c_u_x5170_ 1
     x2722 x4687 2.9478155581283402e-08
     x2722 c_u_x5170_ 1
     x2723 x4687 1.8423847238302142e-05
     x2723 c_u_x5171_ 1
     x2723 c_u_x5172_ 1
     x2724 x4687 3.6847694476604274e-06
     x2724 c_u_x5172_ 1
     x2725 x4687 7.3695388953208526e-07
     x2725 c_u_x5172_ 1
     x2726 x4687 1.4739077790641704e-07
     x2726 c_u_x5172_ 1
     x2727 x4687 2.9478155581283402e-08
     x2727 c_u_x5172_ 1
     x2728 x4687 1.8423847238302142e-05
     x2728 c_u_x5173_ 1
     x2728 c_u_x5174_ 1
     x2729 x4687 3.6847694476604274e-06
     x2729 c_u_x5174_ 1
     x2730 x4687 7.3695388953208526e-07
     x2730 c_u_x5174_ 1
     x2731 x4687 1.4739077790641704e-07
     x2731 c_u_x5174_ 1
     x2732 x4687 2.9478155581283402e-08
     x2732 c_u_x5174_ 1
     x2733 x4687 1.8423847238302142e-05
     x2733 c_u_x5175_ 1
     x2733 c_u_x5176_ 1
     x2734 x4687 3.6847694476604274e-06
     x2734 c_u_x5176_ 1
     x2735 x4687 7.3695388953208526e-07
     x2735 c_u_x5176_ 1
     x2736 x4687 1.4739077790641704e-07
     x2736 c_u_x5176_ 1
     x2737 x4687 2.9478155581283402e-08
     x2737 c_u_x5176_ 1
     x2738 x4687 1.8423847238302142e-05
     x2738 c_u_x5177_ 1
     x2738 c_u_x5178_ 1
     x2739 x4687 3.6847694476604274e-06
     x2739 c_u_x5178_ 1
     x2740 x4687 7.3695388953208526e-07
     x2740 c_u_x5178_ 1
     x2741 x4687 1.4739077790641704e-07
     x2741 c_u_x5178_ 1
     x2742 x4687 1.8423847238302142e-05
     x2742 c_u_x5179_ 1
     x2742 c_u_x5180_ 1
     x2743 x4687 3.6847694476604274e-06
     x2743 c_u_x5180_ 1
     x2744 x4687 7.3695388953208526e-07
     x2744 c_u_x5180_ 1
     x2745 x4687 1.4739077790641704e-07
     x2745 c_u_x5180_ 1
     x2746 x4687 1.8423847238302142e-05
     x2746 c_u_x5181_ 1
     x2746 c_u_x5182_ 1
     x2747 x4687 3.6847694476604274e-06
     x2747 c_u_x5182_ 1
     x2748 x4687 0.001643407173656552
     x2748 c_u_x5183_ 1
     x2748 c_u_x5184_ 1
     x2749 x4687 0.0003286814347313103
     x2749 c_u_x5184_ 1
     x2750 x4687 1.8423847238302142e-05
     x2750 c_u_x5185_ 1
     x2750 c_u_x5186_ 1
     x2751 x4687 3.6847694476604274e-06
     x2751 c_u_x5186_ 1
     x2752 x4687 1.8423847238302142e-05
     x2752 c_u_x5187_ 1
     x2752 c_u_x5188_ 1
     x2753 x4687 3.6847694476604274e-06
     x2753 c_u_x5188_ 1
     x2754 x4687 1.8423847238302142e-05
     x2754 c_u_x5189_ 1
     x2754 c_u_x5190_ 1
     x2755 x4687 3.6847694476604274e-06
     x2755 c_u_x5190_ 1
     x2756 x4687 1.8423847238302142e-05
     x2756 c_u_x5191_ 1
     x2756 c_u_x5192_ 1
     x2757 x4687 3.6847694476604274e-06
     x2757 c_u_x5192_ 1
     x2758 x4687 1.8423847238302142e-05
     x2758 c_u_x5193_ 1
     x2758 c_u_x5194_ 1
     x2759 x4687 3.6847694476604274e-06
     x2759 c_u_x5194_ 1
     x2760 x4687 7.3695388953208526e-07
     x2760 c_u_x5194_ 1
     x2761 x4687 1.8423847238302142e-05
     x2761 c_u_x5195_ 1
     x2761 c_u_x5196_ 1
     x2762 x4687 3.6847694476604274e-06
     x2762 c_u_x5196_ 1
     x2763 x4687 7.3695388953208526e-07
     x2763 c_u_x5196_ 1
     x2764 x4687 1.8423847238302142e-05
     x2764 c_u_x5197_ 1
     x2764 c_u_x5198_ 1
     x2765 x4687 3.6847694476604274e-06
     x2765 c_u_x5198_ 1
     x2766 x4687 7.3695388953208526e-07
     x2766 c_u_x5198_ 1
     x2767 x4687 1.4739077790641704e-07
     x2767 c_u_x5198_ 1
     x2768 x4687 2.9478155581283402e-08
     x2768 c_u_x5198_ 1
     x2769 x4687 1.8423847238302142e-05
     x2769 c_u_x5199_ 1
     x2769 c_u_x5200_ 1
     x2770 x4687 3.6847694476604274e-06
     x2770 c_u_x5200_ 1
     x2771 x4687 7.3695388953208526e-07
     x2771 c_u_x5200_ 1
     x2772 x4687 1.4739077790641704e-07
     x2772 c_u_x5200_ 1
     x2773 x4687 2.9478155581283402e-08
     x2773 c_u_x5200_ 1
     x2774 x4687 1.8423847238302142e-05
     x2774 c_u_x5201_ 1
     x2774 c_u_x5202_ 1
     x2775 x4687 3.6847694476604274e-06
     x2775 c_u_x5202_ 1
     x2776 x4687 7.3695388953208526e-07
     x2776 c_u_x5202_ 1
     x2777 x4687 1.4739077790641704e-07
     x2777 c_u_x5202_ 1
     x2778 x4687 2.9478155581283402e-08
     x2778 c_u_x5202_ 1
     x2779 x4687 5.8956311162566792e-09
     x2779 c_u_x5202_ 1
     x2780 x4687 1.8423847238302142e-05
     x2780 c_u_x5203_ 1
     x2780 c_u_x5204_ 1
     x2781 x4687 3.6847694476604274e-06
     x2781 c_u_x5204_ 1
     x2782 x4687 7.3695388953208526e-07
     x2782 c_u_x5204_ 1
     x2783 x4687 1.4739077790641704e-07
     x2783 c_u_x5204_ 1
     x2784 x4687 2.9478155581283402e-08
     x2784 c_u_x5204_ 1
     x2785 x4687 1.8423847238302142e-05
     x2785 c_u_x5205_ 1
     x2785 c_u_x5206_ 1
     x2786 x4687 3.6847694476604274e-06
     x2786 c_u_x5206_ 1
     x2787 x4687 7.3695388953208526e-07
     x2787 c_u_x5206_ 1
     x2788 x4687 1.4739077790641704e-07
     x2788 c_u_x5206_ 1
     x2789 x4687 2.9478155581283402e-08
     x2789 c_u_x5206_ 1
     x2790 x4687 1.8423847238302142e-05
     x2790 c_u_x5207_ 1
     x2790 c_u_x5208_ 1
     x2791 x4687 3.6847694476604274e-06
     x2791 c_u_x5208_ 1
     x2792 x4687 7.3695388953208526e-07
     x2792 c_u_x5208_ 1
     x2793 x4687 1.4739077790641704e-07
     x2793 c_u_x5208_ 1
     x2794 x4687 2.9478155581283402e-08
     x2794 c_u_x5208_ 1
     x2795 x4687 1.8423847238302142e-05
     x2795 c_u_x5209_ 1
     x2795 c_u_x5210_ 1
     x2796 x4687 3.6847694476604274e-06
     x2796 c_u_x5210_ 1
     x2797 x4687 7.3695388953208526e-07
     x2797 c_u_x5210_ 1
     x2798 x4687 1.4739077790641704e-07
     x2798 c_u_x5210_ 1
     x2799 x4687 1.8423847238302142e-05
     x2799 c_u_x5211_ 1
     x2799 c_u_x5212_ 1
     x2800 x4687 3.6847694476604274e-06
     x2800 c_u_x5212_ 1
     x2801 x4687 7.3695388953208526e-07
     x2801 c_u_x5212_ 1
     x2802 x4687 1.4739077790641704e-07
     x2802 c_u_x5212_ 1
     x2803 x4687 1.8423847238302142e-05
     x2803 c_u_x5213_ 1
     x2803 c_u_x5214_ 1
     x2804 x4687 3.6847694476604274e-06
     x2804 c_u_x5214_ 1
     x2805 x4687 1.8423847238302142e-05
     x2805 c_u_x5215_ 1
     x2805 c_u_x5216_ 1
     x2806 x4687 3.6847694476604274e-06
     x2806 c_u_x5216_ 1
     x2807 x4687 1.8423847238302142e-05
     x2807 c_u_x5217_ 1
     x2807 c_u_x5218_ 1
     x2808 x4687 3.6847694476604274e-06
     x2808 c_u_x5218_ 1
     x2809 x4687 7.3695388953208526e-07
     x2809 c_u_x5218_ 1
     x2810 x4687 1.8423847238302142e-05
     x2810 c_u_x5219_ 1
     x2810 c_u_x5220_ 1
     x2811 x4687 3.6847694476604274e-06
     x2811 c_u_x5220_ 1
     x2812 x4687 7.3695388953208526e-07
     x2812 c_u_x5220_ 1
     x2813 x4687 1.4739077790641704e-07
     x2813 c_u_x5220_ 1
     x2814 x4687 1.8423847238302142e-05
     x2814 c_u_x5221_ 1
     x2814 c_u_x5222_ 1
     x2815 x4687 3.6847694476604274e-06
     x2815 c_u_x5222_ 1
     x2816 x4687 7.3695388953208526e-07
     x2816 c_u_x5222_ 1
     x2817 x4687 1.4739077790641704e-07
     x2817 c_u_x5222_ 1
     x2818 x4687 2.9478155581283402e-08
     x2818 c_u_x5222_ 1
     x2819 x4687 1.8423847238302142e-05
     x2819 c_u_x5223_ 1
     x2819 c_u_x5224_ 1
     x2820 x4687 3.6847694476604274e-06
     x2820 c_u_x5224_ 1
     x2821 x4687 7.3695388953208526e-07
     x2821 c_u_x5224_ 1
     x2822 x4687 1.4739077790641704e-07
     x2822 c_u_x5224_ 1
     x2823 x4687 2.9478155581283402e-08
     x2823 c_u_x5224_ 1
     x2824 x4687 1.8423847238302142e-05
     x2824 c_u_x5225_ 1
     x2824 c_u_x5226_ 1
     x2825 x4687 3.6847694476604274e-06
     x2825 c_u_x5226_ 1
     x2826 x4687 7.3695388953208526e-07
     x2826 c_u_x5226_ 1
     x2827 x4687 1.4739077790641704e-07
     x2827 c_u_x5226_ 1
     x2828 x4687 2.9478155581283402e-08
     x2828 c_u_x5226_ 1
     x2829 x4687 5.8956311162566792e-09
     x2829 c_u_x5226_ 1
     x2830 x4687 1.8423847238302142e-05
     x2830 c_u_x5227_ 1
     x2830 c_u_x5228_ 1
     x2831 x4687 3.6847694476604274e-06
     x2831 c_u_x5228_ 1
     x2832 x4687 7.3695388953208526e-07
     x2832 c_u_x5228_ 1
     x2833 x4687 1.4739077790641704e-07
     x2833 c_u_x5228_ 1
     x2834 x4687 2.9478155581283402e-08
     x2834 c_u_x5228_ 1
     x2835 x4687 5.8956311162566792e-09
     x2835 c_u_x5228_ 1
     x2836 x4687 1.8423847238302142e-05
     x2836 c_u_x5229_ 1
     x2836 c_u_x5230_ 1
     x2837 x4687 3.6847694476604274e-06
     x2837 c_u_x5230_ 1
     x2838 x4687 7.3695388953208526e-07
     x2838 c_u_x5230_ 1
     x2839 x4687 1.4739077790641704e-07
     x2839 c_u_x5230_ 1
     x2840 x4687 2.9478155581283402e-08
     x2840 c_u_x5230_ 1
     x2841 x4687 1.8423847238302142e-05
     x2841 c_u_x5231_ 1
     x2841 c_u_x5232_ 1
     x2842 x4687 3.6847694476604274e-06
     x2842 c_u_x5232_ 1
     x2843 x4687 7.3695388953208526e-07
     x2843 c_u_x5232_ 1
     x2844 x4687 1.4739077790641704e-07
     x2844 c_u_x5232_ 1
     x2845 x4687 2.9478155581283402e-08
     x2845 c_u_x5232_ 1
     x2846 x4687 1.8423847238302142e-05
     x2846 c_u_x5233_ 1
     x2846 c_u_x5234_ 1
     x2847 x4687 3.6847694476604274e-06
     x2847 c_u_x5234_ 1
     x2848 x4687 7.3695388953208526e-07
     x2848 c_u_x5234_ 1
     x2849 x4687 1.4739077790641704e-07
     x2849 c_u_x5234_ 1
     x2850 x4687 2.9478155581283402e-08
     x2850 c_u_x5234_ 1
     x2851 x4687 1.8423847238302142e-05
     x2851 c_u_x5235_ 1
     x2851 c_u_x5236_ 1
     x2852 x4687 3.6847694476604274e-06
     x2852 c_u_x5236_ 1
     x2853 x4687 7.3695388953208526e-07
     x2853 c_u_x5236_ 1
     x2854 x4687 1.8423847238302142e-05
     x2854 c_u_x5237_ 1
     x2854 c_u_x5238_ 1
     x2855 x4687 3.6847694476604274e-06
     x2855 c_u_x5238_ 1
     x2856 x4687 1.8423847238302142e-05
     x2856 c_u_x5239_ 1
     x2856 c_u_x5240_ 1
     x2857 x4687 3.6847694476604274e-06
     x2857 c_u_x5240_ 1
     x2858 x4687 7.3695388953208526e-07
     x2858 c_u_x5240_ 1
     x2859 x4687 1.4739077790641704e-07
     x2859 c_u_x5240_ 1
     x2860 x4687 1.8423847238302142e-05
     x2860 c_u_x5241_ 1
     x2860 c_u_x5242_ 1
     x2861 x4687 3.6847694476604274e-06
     x2861 c_u_x5242_ 1
     x2862 x4687 7.3695388953208526e-07
     x2862 c_u_x5242_ 1
     x2863 x4687 1.4739077790641704e-07
     x2863 c_u_x5242_ 1
     x2864 x4687 1.8423847238302142e-05
     x2864 c_u_x5243_ 1
     x2864 c_u_x5244_ 1
     x2865 x4687 3.6847694476604274e-06
     x2865 c_u_x5244_ 1
     x2866 x4687 7.3695388953208526e-07
     x2866 c_u_x5244_ 1
     x2867 x4687 1.4739077790641704e-07
     x2867 c_u_x5244_ 1
     x2868 x4687 2.9478155581283402e-08
     x2868 c_u_x5244_ 1
     x2869 x4687 1.8423847238302142e-05
     x2869 c_u_x5245_ 1
     x2869 c_u_x5246_ 1
     x2870 x4687 3.6847694476604274e-06
     x2870 c_u_x5246_ 1
     x2871 x4687 7.3695388953208526e-07
     x2871 c_u_x5246_ 1
     x2872 x4687 1.4739077790641704e-07
     x2872 c_u_x5246_ 1
     x2873 x4687 2.9478155581283402e-08
     x2873 c_u_x5246_ 1
     x2874 x4687 1.8423847238302142e-05
     x2874 c_u_x5247_ 1
     x2874 c_u_x5248_ 1
     x2875 x4687 3.6847694476604274e-06
     x2875 c_u_x5248_ 1
     x2876 x4687 7.3695388953208526e-07
     x2876 c_u_x5248_ 1
     x2877 x4687 1.4739077790641704e-07
     x2877 c_u_x5248_ 1
     x2878 x4687 2.9478155581283402e-08
     x2878 c_u_x5248_ 1
     x2879 x4687 1.8423847238302142e-05
     x2879 c_u_x5249_ 1
     x2879 c_u_x5250_ 1
     x2880 x4687 3.6847694476604274e-06
     x2880 c_u_x5250_ 1
     x2881 x4687 7.3695388953208526e-07
     x2881 c_u_x5250_ 1
     x2882 x4687 1.4739077790641704e-07
     x2882 c_u_x5250_ 1
     x2883 x4687 2.9478155581283402e-08
     x2883 c_u_x5250_ 1
     x2884 x4687 5.8956311162566792e-09
     x2884 c_u_x5250_ 1
     x2885 x4687 1.8423847238302142e-05
     x2885 c_u_x5251_ 1
     x2885 c_u_x5252_ 1
     x2886 x4687 3.6847694476604274e-06
     x2886 c_u_x5252_ 1
     x2887 x4687 7.3695388953208526e-07
     x2887 c_u_x5252_ 1
     x2888 x4687 1.4739077790641704e-07
     x2888 c_u_x5252_ 1
     x2889 x4687 2.9478155581283402e-08
     x2889 c_u_x5252_ 1
     x2890 x4687 1.8423847238302142e-05
     x2890 c_u_x5253_ 1
     x2890 c_u_x5254_ 1
     x2891 x4687 3.6847694476604274e-06
     x2891 c_u_x5254_ 1
     x2892 x4687 7.3695388953208526e-07
     x2892 c_u_x5254_ 1
     x2893 x4687 1.4739077790641704e-07
     x2893 c_u_x5254_ 1
     x2894 x4687 2.9478155581283402e-08
     x2894 c_u_x5254_ 1
     x2895 x4687 1.8423847238302142e-05
     x2895 c_u_x5255_ 1
     x2895 c_u_x5256_ 1
     x2896 x4687 3.6847694476604274e-06
     x2896 c_u_x5256_ 1
     x2897 x4687 7.3695388953208526e-07
     x2897 c_u_x5256_ 1
     x2898 x4687 1.4739077790641704e-07
     x2898 c_u_x5256_ 1
     x2899 x4687 1.8423847238302142e-05
     x2899 c_u_x5257_ 1
     x2899 c_u_x5258_ 1
     x2900 x4687 3.6847694476604274e-06
     x2900 c_u_x5258_ 1
     x2901 x4687 7.3695388953208526e-07
     x2901 c_u_x5258_ 1
     x2902 x4687 1.8423847238302142e-05
     x2902 c_u_x5259_ 1
     x2902 c_u_x5260_ 1
     x2903 x4687 3.6847694476604274e-06
     x2903 c_u_x5260_ 1
     x2904 x4687 1.8423847238302142e-05
     x2904 c_u_x5261_ 1
     x2904 c_u_x5262_ 1
     x2905 x4687 3.6847694476604274e-06
     x2905 c_u_x5262_ 1
     x2906 x4687 7.3695388953208526e-07
     x2906 c_u_x5262_ 1
     x2907 x4687 1.4739077790641704e-07
     x2907 c_u_x5262_ 1
     x2908 x4687 1.8423847238302142e-05
     x2908 c_u_x5263_ 1
     x2908 c_u_x5264_ 1
     x2909 x4687 3.6847694476604274e-06
     x2909 c_u_x5264_ 1
     x2910 x4687 7.3695388953208526e-07
     x2910 c_u_x5264_ 1
     x2911 x4687 1.4739077790641704e-07
     x2911 c_u_x5264_ 1
     x2912 x4687 1.8423847238302142e-05
     x2912 c_u_x5265_ 1
     x2912 c_u_x5266_ 1
     x2913 x4687 3.6847694476604274e-06
     x2913 c_u_x5266_ 1
     x2914 x4687 7.3695388953208526e-07
     x2914 c_u_x5266_ 1
     x2915 x4687 1.4739077790641704e-07
     x2915 c_u_x5266_ 1
     x2916 x4687 2.9478155581283402e-08
     x2916 c_u_x5266_ 1
     x2917 x4687 1.8423847238302142e-05
     x2917 c_u_x5267_ 1
     x2917 c_u_x5268_ 1
     x2918 x4687 3.6847694476604274e-06
     x2918 c_u_x5268_ 1
     x2919 x4687 7.3695388953208526e-07
     x2919 c_u_x5268_ 1
     x2920 x4687 1.4739077790641704e-07
     x2920 c_u_x5268_ 1
     x2921 x4687 2.9478155581283402e-08
     x2921 c_u_x5268_ 1
     x2922 x4687 1.8423847238302142e-05
     x2922 c_u_x5269_ 1
     x2922 c_u_x5270_ 1
     x2923 x4687 3.6847694476604274e-06
     x2923 c_u_x5270_ 1
     x2924 x4687 7.3695388953208526e-07
     x2924 c_u_x5270_ 1
     x2925 x4687 1.4739077790641704e-07
     x2925 c_u_x5270_ 1
     x2926 x4687 2.9478155581283402e-08
     x2926 c_u_x5270_ 1
     x2927 x4687 1.8423847238302142e-05
     x2927 c_u_x5271_ 1
     x2927 c_u_x5272_ 1
     x2928 x4687 3.6847694476604274e-06
     x2928 c_u_x5272_ 1
     x2929 x4687 7.3695388953208526e-07
     x2929 c_u_x5272_ 1
     x2930 x4687 1.4739077790641704e-07
     x2930 c_u_x5272_ 1
     x2931 x4687 2.9478155581283402e-08
     x2931 c_u_x5272_ 1
     x2932 x4687 1.8423847238302142e-05
     x2932 c_u_x5273_ 1
     x2932 c_u_x5274_ 1
     x2933 x4687 3.6847694476604274e-06
     x2933 c_u_x5274_ 1
     x2934 x4687 7.3695388953208526e-07
     x2934 c_u_x5274_ 1
     x2935 x4687 1.4739077790641704e-07
     x2935 c_u_x5274_ 1
     x2936 x4687 2.9478155581283402e-08
     x2936 c_u_x5274_ 1
     x2937 x4687 1.8423847238302142e-05
     x2937 c_u_x5275_ 1
     x2937 c_u_x5276_ 1
     x2938 x4687 3.6847694476604274e-06
     x2938 c_u_x5276_ 1
     x2939 x4687 7.3695388953208526e-07
     x2939 c_u_x5276_ 1
     x2940 x4687 1.4739077790641704e-07
     x2940 c_u_x5276_ 1
     x2941 x4687 1.8423847238302142e-05
     x2941 c_u_x5277_ 1
     x2941 c_u_x5278_ 1
     x2942 x4687 3.6847694476604274e-06
     x2942 c_u_x5278_ 1
     x2943 x4687 7.3695388953208526e-07
     x2943 c_u_x5278_ 1
     x2944 x4687 1.4739077790641704e-07
     x2944 c_u_x5278_ 1
     x2945 x4687 1.8423847238302142e-05
     x2945 c_u_x5279_ 1
     x2945 c_u_x5280_ 1
     x2946 x4687 3.6847694476604274e-06
     x2946 c_u_x5280_ 1
     x2947 x4687 7.3695388953208526e-07
     x2947 c_u_x5280_ 1
     x2948 x4687 1.8423847238302142e-05
     x2948 c_u_x5281_ 1
     x2948 c_u_x5282_ 1
     x2949 x4687 3.6847694476604274e-06
     x2949 c_u_x5282_ 1
     x2950 x4687 7.3695388953208526e-07
     x2950 c_u_x5282_ 1
     x2951 x4687 1.8423847238302142e-05
     x2951 c_u_x5283_ 1
     x2951 c_u_x5284_ 1
     x2952 x4687 3.6847694476604274e-06
     x2952 c_u_x5284_ 1
     x2953 x4687 7.3695388953208526e-07
     x2953 c_u_x5284_ 1
     x2954 x4687 1.4739077790641704e-07
     x2954 c_u_x5284_ 1
     x2955 x4687 1.8423847238302142e-05
     x2955 c_u_x5285_ 1
     x2955 c_u_x5286_ 1
     x2956 x4687 3.6847694476604274e-06
     x2956 c_u_x5286_ 1
     x2957 x4687 7.3695388953208526e-07
     x2957 c_u_x5286_ 1
     x2958 x4687 1.4739077790641704e-07
     x2958 c_u_x5286_ 1
     x2959 x4687 1.8423847238302142e-05
     x2959 c_u_x5287_ 1
     x2959 c_u_x5288_ 1
     x2960 x4687 3.6847694476604274e-06
     x2960 c_u_x5288_ 1
     x2961 x4687 7.3695388953208526e-07
     x2961 c_u_x5288_ 1
     x2962 x4687 1.4739077790641704e-07
     x2962 c_u_x5288_ 1
     x2963 x4687 2.9478155581283402e-08
     x2963 c_u_x5288_ 1
     x2964 x4687 1.8423847238302142e-05
     x2964 c_u_x5289_ 1
     x2964 c_u_x5290_ 1
     x2965 x4687 3.6847694476604274e-06
     x2965 c_u_x5290_ 1
     x2966 x4687 7.3695388953208526e-07
     x2966 c_u_x5290_ 1
     x2967 x4687 1.4739077790641704e-07
     x2967 c_u_x5290_ 1
     x2968 x4687 2.9478155581283402e-08
     x2968 c_u_x5290_ 1
     x2969 x4687 1.8423847238302142e-05
     x2969 c_u_x5291_ 1
     x2969 c_u_x5292_ 1
     x2970 x4687 3.6847694476604274e-06
     x2970 c_u_x5292_ 1
     x2971 x4687 7.3695388953208526e-07
     x2971 c_u_x5292_ 1
     x2972 x4687 1.4739077790641704e-07
     x2972 c_u_x5292_ 1
     x2973 x4687 2.9478155581283402e-08
     x2973 c_u_x5292_ 1
     x2974 x4687 1.8423847238302142e-05
     x2974 c_u_x5293_ 1
     x2974 c_u_x5294_ 1
     x2975 x4687 3.6847694476604274e-06
     x2975 c_u_x5294_ 1
     x2976 x4687 7.3695388953208526e-07
     x2976 c_u_x5294_ 1
     x2977 x4687 1.4739077790641704e-07
     x2977 c_u_x5294_ 1
     x2978 x4687 2.9478155581283402e-08
     x2978 c_u_x5294_ 1
     x2979 x4687 1.8423847238302142e-05
     x2979 c_u_x5295_ 1
     x2979 c_u_x5296_ 1
     x2980 x4687 3.6847694476604274e-06
     x2980 c_u_x5296_ 1
     x2981 x4687 7.3695388953208526e-07
     x2981 c_u_x5296_ 1
     x2982 x4687 1.4739077790641704e-07
     x2982 c_u_x5296_ 1
     x2983 x4687 2.9478155581283402e-08
     x2983 c_u_x5296_ 1
     x2984 x4687 1.8423847238302142e-05
     x2984 c_u_x5297_ 1
     x2984 c_u_x5298_ 1
     x2985 x4687 3.6847694476604274e-06
     x2985 c_u_x5298_ 1
     x2986 x4687 7.3695388953208526e-07
     x2986 c_u_x5298_ 1
     x2987 x4687 1.4739077790641704e-07
     x2987 c_u_x5298_ 1
     x2988 x4687 1.8423847238302142e-05
     x2988 c_u_x5299_ 1
     x2988 c_u_x5300_ 1
     x2989 x4687 3.6847694476604274e-06
     x2989 c_u_x5300_ 1
     x2990 x4687 7.3695388953208526e-07
     x2990 c_u_x5300_ 1
     x2991 x4687 1.4739077790641704e-07
     x2991 c_u_x5300_ 1
     x2992 x4687 1.8423847238302142e-05
     x2992 c_u_x5301_ 1
     x2992 c_u_x5302_ 1
     x2993 x4687 3.6847694476604274e-06
     x2993 c_u_x5302_ 1
     x2994 x4687 7.3695388953208526e-07
     x2994 c_u_x5302_ 1
     x2995 x4687 1.8423847238302142e-05
     x2995 c_u_x5303_ 1
     x2995 c_u_x5304_ 1
     x2996 x4687 3.6847694476604274e-06
     x2996 c_u_x5304_ 1
     x2997 x4687 7.3695388953208526e-07
     x2997 c_u_x5304_ 1
     x2998 x4687 1.4739077790641704e-07
     x2998 c_u_x5304_ 1
     x2999 x4687 1.8423847238302142e-05
     x2999 c_u_x5305_ 1
     x2999 c_u_x5306_ 1
     x3000 x4687 3.6847694476604274e-06
     x3000 c_u_x5306_ 1
     x3001 x4687 7.3695388953208526e-07
     x3001 c_u_x5306_ 1
     x3002 x4687 1.4739077790641704e-07
     x3002 c_u_x5306_ 1
     x3003 x4687 2.9478155581283402e-08
     x3003 c_u_x5306_ 1
     x3004 x4687 1.8423847238302142e-05
     x3004 c_u_x5307_ 1
     x3004 c_u_x5308_ 1
     x3005 x4687 3.6847694476604274e-06
     x3005 c_u_x5308_ 1
     x3006 x4687 7.3695388953208526e-07
     x3006 c_u_x5308_ 1
     x3007 x4687 1.4739077790641704e-07
     x3007 c_u_x5308_ 1
     x3008 x4687 2.9478155581283402e-08
     x3008 c_u_x5308_ 1
     x3009 x4687 5.8956311162566792e-09
     x3009 c_u_x5308_ 1
     x3010 x4687 1.8423847238302142e-05
     x3010 c_u_x5309_ 1
     x3010 c_u_x5310_ 1
     x3011 x4687 3.6847694476604274e-06
     x3011 c_u_x5310_ 1
     x3012 x4687 7.3695388953208526e-07
     x3012 c_u_x5310_ 1
     x3013 x4687 1.4739077790641704e-07
     x3013 c_u_x5310_ 1
     x3014 x4687 2.9478155581283402e-08
     x3014 c_u_x5310_ 1
     x3015 x4687 1.8423847238302142e-05
     x3015 c_u_x5311_ 1
     x3015 c_u_x5312_ 1
     x3016 x4687 3.6847694476604274e-06
     x3016 c_u_x5312_ 1
     x3017 x4687 7.3695388953208526e-07
     x3017 c_u_x5312_ 1
     x3018 x4687 1.4739077790641704e-07
     x3018 c_u_x5312_ 1
     x3019 x4687 2.9478155581283402e-08
     x3019 c_u_x5312_ 1
     x3020 x4687 1.8423847238302142e-05
     x3020 c_u_x5313_ 1
     x3020 c_u_x5314_ 1
     x3021 x4687 3.6847694476604274e-06
     x3021 c_u_x5314_ 1
     x3022 x4687 7.3695388953208526e-07
     x3022 c_u_x5314_ 1
     x3023 x4687 1.4739077790641704e-07
     x3023 c_u_x5314_ 1
     x3024 x4687 2.9478155581283402e-08
     x3024 c_u_x5314_ 1
     x3025 x4687 1.8423847238302142e-05
     x3025 c_u_x5315_ 1
     x3025 c_u_x5316_ 1
     x3026 x4687 3.6847694476604274e-06
     x3026 c_u_x5316_ 1
     x3027 x4687 7.3695388953208526e-07
     x3027 c_u_x5316_ 1
     x3028 x4687 1.4739077790641704e-07
     x3028 c_u_x5316_ 1
     x3029 x4687 2.9478155581283402e-08
     x3029 c_u_x5316_ 1
     x3030 x4687 1.8423847238302142e-05
     x3030 c_u_x5317_ 1
     x3030 c_u_x5318_ 1
     x3031 x4687 3.6847694476604274e-06
     x3031 c_u_x5318_ 1
     x3032 x4687 7.3695388953208526e-07
     x3032 c_u_x5318_ 1
     x3033 x4687 1.4739077790641704e-07
     x3033 c_u_x5318_ 1
     x3034 x4687 1.8423847238302142e-05
     x3034 c_u_x5319_ 1
     x3034 c_u_x5320_ 1
     x3035 x4687 3.6847694476604274e-06
     x3035 c_u_x5320_ 1
     x3036 x4687 7.3695388953208526e-07
     x3036 c_u_x5320_ 1
     x3037 x4687 1.8423847238302142e-05
     x3037 c_u_x5321_ 1
     x3037 c_u_x5322_ 1
     x3038 x4687 3.6847694476604274e-06
     x3038 c_u_x5322_ 1
     x3039 x4687 1.8423847238302142e-05
     x3039 c_u_x5323_ 1
     x3039 c_u_x5324_ 1
     x3040 x4687 3.6847694476604274e-06
     x3040 c_u_x5324_ 1
     x3041 x4687 7.3695388953208526e-07
     x3041 c_u_x5324_ 1
     x3042 x4687 1.8423847238302142e-05
     x3042 c_u_x5325_ 1
     x3042 c_u_x5326_ 1
     x3043 x4687 3.6847694476604274e-06
     x3043 c_u_x5326_ 1
     x3044 x4687 7.3695388953208526e-07
     x3044 c_u_x5326_ 1
     x3045 x4687 1.4739077790641704e-07
     x3045 c_u_x5326_ 1
     x3046 x4687 2.9478155581283402e-08
     x3046 c_u_x5326_ 1
     x3047 x4687 1.8423847238302142e-05
     x3047 c_u_x5327_ 1
     x3047 c_u_x5328_ 1
     x3048 x4687 3.6847694476604274e-06
     x3048 c_u_x5328_ 1
     x3049 x4687 7.3695388953208526e-07
     x3049 c_u_x5328_ 1
     x3050 x4687 1.4739077790641704e-07
     x3050 c_u_x5328_ 1
     x3051 x4687 2.9478155581283402e-08
     x3051 c_u_x5328_ 1
     x3052 x4687 1.8423847238302142e-05
     x3052 c_u_x5329_ 1
     x3052 c_u_x5330_ 1
     x3053 x4687 3.6847694476604274e-06
     x3053 c_u_x5330_ 1
     x3054 x4687 7.3695388953208526e-07
     x3054 c_u_x5330_ 1
     x3055 x4687 1.4739077790641704e-07
     x3055 c_u_x5330_ 1
     x3056 x4687 2.9478155581283402e-08
     x3056 c_u_x5330_ 1
     x3057 x4687 5.8956311162566792e-09
     x3057 c_u_x5330_ 1
     x3058 x4687 1.8423847238302142e-05
     x3058 c_u_x5331_ 1
     x3058 c_u_x5332_ 1
     x3059 x4687 3.6847694476604274e-06
     x3059 c_u_x5332_ 1
     x3060 x4687 7.3695388953208526e-07
     x3060 c_u_x5332_ 1
     x3061 x4687 1.4739077790641704e-07
     x3061 c_u_x5332_ 1
     x3062 x4687 2.9478155581283402e-08
     x3062 c_u_x5332_ 1
     x3063 x4687 5.8956311162566792e-09
     x3063 c_u_x5332_ 1
     x3064 x4687 1.8423847238302142e-05
     x3064 c_u_x5333_ 1
     x3064 c_u_x5334_ 1
     x3065 x4687 3.6847694476604274e-06
     x3065 c_u_x5334_ 1
     x3066 x4687 7.3695388953208526e-07
     x3066 c_u_x5334_ 1
     x3067 x4687 1.4739077790641704e-07
     x3067 c_u_x5334_ 1
     x3068 x4687 2.9478155581283402e-08
     x3068 c_u_x5334_ 1
     x3069 x4687 1.8423847238302142e-05
     x3069 c_u_x5335_ 1
     x3069 c_u_x5336_ 1
     x3070 x4687 3.6847694476604274e-06
     x3070 c_u_x5336_ 1
     x3071 x4687 7.3695388953208526e-07
     x3071 c_u_x5336_ 1
     x3072 x4687 1.4739077790641704e-07
     x3072 c_u_x5336_ 1
     x3073 x4687 2.9478155581283402e-08
     x3073 c_u_x5336_ 1
     x3074 x4687 1.8423847238302142e-05
     x3074 c_u_x5337_ 1
     x3074 c_u_x5338_ 1
     x3075 x4687 3.6847694476604274e-06
     x3075 c_u_x5338_ 1
     x3076 x4687 7.3695388953208526e-07
     x3076 c_u_x5338_ 1
     x3077 x4687 1.4739077790641704e-07
     x3077 c_u_x5338_ 1
     x3078 x4687 2.9478155581283402e-08
     x3078 c_u_x5338_ 1
     x3079 x4687 1.8423847238302142e-05
     x3079 c_u_x5339_ 1
     x3079 c_u_x5340_ 1
     x3080 x4687 3.6847694476604274e-06
     x3080 c_u_x5340_ 1
     x3081 x4687 7.3695388953208526e-07
     x3081 c_u_x5340_ 1
     x3082 x4687 1.4739077790641704e-07
     x3082 c_u_x5340_ 1
     x3083 x4687 1.8423847238302142e-05
     x3083 c_u_x5341_ 1
     x3083 c_u_x5342_ 1
     x3084 x4687 3.6847694476604274e-06
     x3084 c_u_x5342_ 1
     x3085 x4687 1.8423847238302142e-05
     x3085 c_u_x5343_ 1
     x3085 c_u_x5344_ 1
     x3086 x4687 3.6847694476604274e-06
     x3086 c_u_x5344_ 1
     x3087 x4687 1.8423847238302142e-05
     x3087 c_u_x5345_ 1
     x3087 c_u_x5346_ 1
     x3088 x4687 3.6847694476604274e-06
     x3088 c_u_x5346_ 1
     x3089 x4687 7.3695388953208526e-07
     x3089 c_u_x5346_ 1
     x3090 x4687 1.4739077790641704e-07
     x3090 c_u_x5346_ 1
     x3091 x4687 1.8423847238302142e-05
     x3091 c_u_x5347_ 1
     x3091 c_u_x5348_ 1
     x3092 x4687 3.6847694476604274e-06
     x3092 c_u_x5348_ 1
     x3093 x4687 7.3695388953208526e-07
     x3093 c_u_x5348_ 1
     x3094 x4687 1.4739077790641704e-07
     x3094 c_u_x5348_ 1
     x3095 x4687 2.9478155581283402e-08
     x3095 c_u_x5348_ 1
     x3096 x4687 1.8423847238302142e-05
     x3096 c_u_x5349_ 1
     x3096 c_u_x5350_ 1
     x3097 x4687 3.6847694476604274e-06
     x3097 c_u_x5350_ 1
     x3098 x4687 7.3695388953208526e-07
     x3098 c_u_x5350_ 1
     x3099 x4687 1.4739077790641704e-07
     x3099 c_u_x5350_ 1
     x3100 x4687 2.9478155581283402e-08
     x3100 c_u_x5350_ 1
     x3101 x4687 1.8423847238302142e-05
     x3101 c_u_x5351_ 1
     x3101 c_u_x5352_ 1
     x3102 x4687 3.6847694476604274e-06
     x3102 c_u_x5352_ 1
     x3103 x4687 7.3695388953208526e-07
     x3103 c_u_x5352_ 1
     x3104 x4687 1.4739077790641704e-07
     x3104 c_u_x5352_ 1
     x3105 x4687 2.9478155581283402e-08
     x3105 c_u_x5352_ 1
     x3106 x4687 1.8423847238302142e-05
     x3106 c_u_x5353_ 1
     x3106 c_u_x5354_ 1
     x3107 x4687 3.6847694476604274e-06
     x3107 c_u_x5354_ 1
     x3108 x4687 7.3695388953208526e-07
     x3108 c_u_x5354_ 1
     x3109 x4687 1.4739077790641704e-07
     x3109 c_u_x5354_ 1
     x3110 x4687 2.9478155581283402e-08
     x3110 c_u_x5354_ 1
     x3111 x4687 5.8956311162566792e-09
     x3111 c_u_x5354_ 1
     x3112 x4687 1.8423847238302142e-05
     x3112 c_u_x5355_ 1
     x3112 c_u_x5356_ 1
     x3113 x4687 3.6847694476604274e-06
     x3113 c_u_x5356_ 1
     x3114 x4687 7.3695388953208526e-07
     x3114 c_u_x5356_ 1
     x3115 x4687 1.4739077790641704e-07
     x3115 c_u_x5356_ 1
     x3116 x4687 2.9478155581283402e-08
     x3116 c_u_x5356_ 1
     x3117 x4687 1.8423847238302142e-05
     x3117 c_u_x5357_ 1
     x3117 c_u_x5358_ 1
     x3118 x4687 3.6847694476604274e-06
     x3118 c_u_x5358_ 1
     x3119 x4687 7.3695388953208526e-07
     x3119 c_u_x5358_ 1
     x3120 x4687 1.4739077790641704e-07
     x3120 c_u_x5358_ 1
     x3121 x4687 2.9478155581283402e-08
     x3121 c_u_x5358_ 1
     x3122 x4687 1.8423847238302142e-05
     x3122 c_u_x5359_ 1
     x3122 c_u_x5360_ 1
     x3123 x4687 3.6847694476604274e-06
     x3123 c_u_x5360_ 1
     x3124 x4687 7.3695388953208526e-07
     x3124 c_u_x5360_ 1
     x3125 x4687 1.4739077790641704e-07
     x3125 c_u_x5360_ 1
     x3126 x4687 2.9478155581283402e-08
     x3126 c_u_x5360_ 1
     x3127 x4687 1.8423847238302142e-05
     x3127 c_u_x5361_ 1
     x3127 c_u_x5362_ 1
     x3128 x4687 3.6847694476604274e-06
     x3128 c_u_x5362_ 1
     x3129 x4687 7.3695388953208526e-07
     x3129 c_u_x5362_ 1
     x3130 x4687 1.8423847238302142e-05
     x3130 c_u_x5363_ 1
     x3130 c_u_x5364_ 1
     x3131 x4687 3.6847694476604274e-06
     x3131 c_u_x5364_ 1
     x3132 x4687 1.8423847238302142e-05
     x3132 c_u_x5365_ 1
     x3132 c_u_x5366_ 1
     x3133 x4687 3.6847694476604274e-06
     x3133 c_u_x5366_ 1
     x3134 x4687 7.3695388953208526e-07
     x3134 c_u_x5366_ 1
     x3135 x4687 1.8423847238302142e-05
     x3135 c_u_x5367_ 1
     x3135 c_u_x5368_ 1
     x3136 x4687 3.6847694476604274e-06
     x3136 c_u_x5368_ 1
     x3137 x4687 7.3695388953208526e-07
     x3137 c_u_x5368_ 1
     x3138 x4687 1.4739077790641704e-07
     x3138 c_u_x5368_ 1
     x3139 x4687 1.8423847238302142e-05
     x3139 c_u_x5369_ 1
     x3139 c_u_x5370_ 1
     x3140 x4687 3.6847694476604274e-06
     x3140 c_u_x5370_ 1
     x3141 x4687 7.3695388953208526e-07
     x3141 c_u_x5370_ 1
     x3142 x4687 1.4739077790641704e-07
     x3142 c_u_x5370_ 1
     x3143 x4687 2.9478155581283402e-08
     x3143 c_u_x5370_ 1
     x3144 x4687 1.8423847238302142e-05
     x3144 c_u_x5371_ 1
     x3144 c_u_x5372_ 1
     x3145 x4687 3.6847694476604274e-06
     x3145 c_u_x5372_ 1
     x3146 x4687 7.3695388953208526e-07
     x3146 c_u_x5372_ 1
     x3147 x4687 1.4739077790641704e-07
     x3147 c_u_x5372_ 1
     x3148 x4687 2.9478155581283402e-08
     x3148 c_u_x5372_ 1
     x3149 x4687 1.8423847238302142e-05
     x3149 c_u_x5373_ 1
     x3149 c_u_x5374_ 1
     x3150 x4687 3.6847694476604274e-06
     x3150 c_u_x5374_ 1
     x3151 x4687 7.3695388953208526e-07
     x3151 c_u_x5374_ 1
     x3152 x4687 1.4739077790641704e-07
     x3152 c_u_x5374_ 1
     x3153 x4687 2.9478155581283402e-08
     x3153 c_u_x5374_ 1
     x3154 x4687 1.8423847238302142e-05
     x3154 c_u_x5375_ 1
     x3154 c_u_x5376_ 1
     x3155 x4687 3.6847694476604274e-06
     x3155 c_u_x5376_ 1
     x3156 x4687 7.3695388953208526e-07
     x3156 c_u_x5376_ 1
     x3157 x4687 1.4739077790641704e-07
     x3157 c_u_x5376_ 1
     x3158 x4687 2.9478155581283402e-08
     x3158 c_u_x5376_ 1
     x3159 x4687 1.8423847238302142e-05
     x3159 c_u_x5377_ 1
     x3159 c_u_x5378_ 1
     x3160 x4687 3.6847694476604274e-06
     x3160 c_u_x5378_ 1
     x3161 x4687 7.3695388953208526e-07
     x3161 c_u_x5378_ 1
     x3162 x4687 1.4739077790641704e-07
     x3162 c_u_x5378_ 1
     x3163 x4687 2.9478155581283402e-08
     x3163 c_u_x5378_ 1
     x3164 x4687 5.8956311162566792e-09
     x3164 c_u_x5378_ 1
     x3165 x4687 1.8423847238302142e-05
     x3165 c_u_x5379_ 1
     x3165 c_u_x5380_ 1
     x3166 x4687 3.6847694476604274e-06
     x3166 c_u_x5380_ 1
     x3167 x4687 7.3695388953208526e-07
     x3167 c_u_x5380_ 1
     x3168 x4687 1.4739077790641704e-07
     x3168 c_u_x5380_ 1
     x3169 x4687 2.9478155581283402e-08
     x3169 c_u_x5380_ 1
     x3170 x4687 1.8423847238302142e-05
     x3170 c_u_x5381_ 1
     x3170 c_u_x5382_ 1
     x3171 x4687 3.6847694476604274e-06
     x3171 c_u_x5382_ 1
     x3172 x4687 7.3695388953208526e-07
     x3172 c_u_x5382_ 1
     x3173 x4687 1.4739077790641704e-07
     x3173 c_u_x5382_ 1
     x3174 x4687 1.8423847238302142e-05
     x3174 c_u_x5383_ 1
     x3174 c_u_x5384_ 1
     x3175 x4687 3.6847694476604274e-06
     x3175 c_u_x5384_ 1
     x3176 x4687 7.3695388953208526e-07
     x3176 c_u_x5384_ 1
     x3177 x4687 1.8423847238302142e-05
     x3177 c_u_x5385_ 1
     x3177 c_u_x5386_ 1
     x3178 x4687 3.6847694476604274e-06
     x3178 c_u_x5386_ 1
     x3179 x4687 7.3695388953208526e-07
     x3179 c_u_x5386_ 1
     x3180 x4687 1.8423847238302142e-05
     x3180 c_u_x5387_ 1
     x3180 c_u_x5388_ 1
     x3181 x4687 3.6847694476604274e-06
     x3181 c_u_x5388_ 1
     x3182 x4687 7.3695388953208526e-07
     x3182 c_u_x5388_ 1
     x3183 x4687 1.4739077790641704e-07
     x3183 c_u_x5388_ 1
     x3184 x4687 1.8423847238302142e-05
     x3184 c_u_x5389_ 1
     x3184 c_u_x5390_ 1
     x3185 x4687 3.6847694476604274e-06
     x3185 c_u_x5390_ 1
     x3186 x4687 7.3695388953208526e-07
     x3186 c_u_x5390_ 1
     x3187 x4687 1.4739077790641704e-07
     x3187 c_u_x5390_ 1
     x3188 x4687 2.9478155581283402e-08
     x3188 c_u_x5390_ 1
     x3189 x4687 1.8423847238302142e-05
     x3189 c_u_x5391_ 1
     x3189 c_u_x5392_ 1
     x3190 x4687 3.6847694476604274e-06
     x3190 c_u_x5392_ 1
     x3191 x4687 7.3695388953208526e-07
     x3191 c_u_x5392_ 1
     x3192 x4687 1.4739077790641704e-07
     x3192 c_u_x5392_ 1
     x3193 x4687 2.9478155581283402e-08
     x3193 c_u_x5392_ 1
     x3194 x4687 1.8423847238302142e-05
     x3194 c_u_x5393_ 1
     x3194 c_u_x5394_ 1
     x3195 x4687 3.6847694476604274e-06
     x3195 c_u_x5394_ 1
     x3196 x4687 7.3695388953208526e-07
     x3196 c_u_x5394_ 1
     x3197 x4687 1.4739077790641704e-07
     x3197 c_u_x5394_ 1
     x3198 x4687 2.9478155581283402e-08
     x3198 c_u_x5394_ 1
     x3199 x4687 1.8423847238302142e-05
     x3199 c_u_x5395_ 1
     x3199 c_u_x5396_ 1
     x3200 x4687 3.6847694476604274e-06
     x3200 c_u_x5396_ 1
     x3201 x4687 7.3695388953208526e-07
     x3201 c_u_x5396_ 1
     x3202 x4687 1.4739077790641704e-07
     x3202 c_u_x5396_ 1
     x3203 x4687 2.9478155581283402e-08
     x3203 c_u_x5396_ 1
     x3204 x4687 1.8423847238302142e-05
     x3204 c_u_x5397_ 1
     x3204 c_u_x5398_ 1
     x3205 x4687 3.6847694476604274e-06
     x3205 c_u_x5398_ 1
     x3206 x4687 7.3695388953208526e-07
     x3206 c_u_x5398_ 1
     x3207 x4687 1.4739077790641704e-07
     x3207 c_u_x5398_ 1
     x3208 x4687 1.8423847238302142e-05
     x3208 c_u_x5399_ 1
     x3208 c_u_x5400_ 1
     x3209 x4687 3.6847694476604274e-06
     x3209 c_u_x5400_ 1
     x3210 x4687 7.3695388953208526e-07
     x3210 c_u_x5400_ 1
     x3211 x4687 1.8423847238302142e-05
     x3211 c_u_x5401_ 1
     x3211 c_u_x5402_ 1
     x3212 x4687 3.6847694476604274e-06
     x3212 c_u_x5402_ 1
     x3213 x4687 1.8423847238302142e-05
     x3213 c_u_x5403_ 1
     x3213 c_u_x5404_ 1
     x3214 x4687 3.6847694476604274e-06
     x3214 c_u_x5404_ 1
     x3215 x4687 7.3695388953208526e-07
     x3215 c_u_x5404_ 1
     x3216 x4687 1.8423847238302142e-05
     x3216 c_u_x5405_ 1
     x3216 c_u_x5406_ 1
     x3217 x4687 3.6847694476604274e-06
     x3217 c_u_x5406_ 1
     x3218 x4687 7.3695388953208526e-07
     x3218 c_u_x5406_ 1
     x3219 x4687 1.4739077790641704e-07
     x3219 c_u_x5406_ 1
     x3220 x4687 1.8423847238302142e-05
     x3220 c_u_x5407_ 1
     x3220 c_u_x5408_ 1
     x3221 x4687 3.6847694476604274e-06
     x3221 c_u_x5408_ 1
     x3222 x4687 7.3695388953208526e-07
     x3222 c_u_x5408_ 1
     x3223 x4687 1.4739077790641704e-07
     x3223 c_u_x5408_ 1
     x3224 x4687 1.8423847238302142e-05
     x3224 c_u_x5409_ 1
     x3224 c_u_x5410_ 1
     x3225 x4687 3.6847694476604274e-06
     x3225 c_u_x5410_ 1
     x3226 x4687 7.3695388953208526e-07
     x3226 c_u_x5410_ 1
     x3227 x4687 1.4739077790641704e-07
     x3227 c_u_x5410_ 1
     x3228 x4687 2.9478155581283402e-08
     x3228 c_u_x5410_ 1
     x3229 x4687 1.8423847238302142e-05
     x3229 c_u_x5411_ 1
     x3229 c_u_x5412_ 1
     x3230 x4687 3.6847694476604274e-06
     x3230 c_u_x5412_ 1
     x3231 x4687 7.3695388953208526e-07
     x3231 c_u_x5412_ 1
     x3232 x4687 1.4739077790641704e-07
     x3232 c_u_x5412_ 1
     x3233 x4687 2.9478155581283402e-08
     x3233 c_u_x5412_ 1
     x3234 x4687 1.8423847238302142e-05
     x3234 c_u_x5413_ 1
     x3234 c_u_x5414_ 1
     x3235 x4687 3.6847694476604274e-06
     x3235 c_u_x5414_ 1
     x3236 x4687 7.3695388953208526e-07
     x3236 c_u_x5414_ 1
     x3237 x4687 1.4739077790641704e-07
     x3237 c_u_x5414_ 1
     x3238 x4687 1.8423847238302142e-05
     x3238 c_u_x5415_ 1
     x3238 c_u_x5416_ 1
     x3239 x4687 3.6847694476604274e-06
     x3239 c_u_x5416_ 1
     x3240 x4687 7.3695388953208526e-07
     x3240 c_u_x5416_ 1
     x3241 x4687 0.00056008495604438534
     x3241 c_u_x5417_ 1
     x3241 c_u_x5418_ 1
     x3242 x4687 0.00011201699120887704
     x3242 c_u_x5418_ 1
     x3243 x4687 1.8423847238302142e-05
     x3243 c_u_x5419_ 1
     x3243 c_u_x5420_ 1
     x3244 x4687 3.6847694476604274e-06
     x3244 c_u_x5420_ 1
     x3245 x4687 7.3695388953208526e-07
     x3245 c_u_x5420_ 1
     x3246 x4687 1.8423847238302142e-05
     x3246 c_u_x5421_ 1
     x3246 c_u_x5422_ 1
     x3247 x4687 3.6847694476604274e-06
     x3247 c_u_x5422_ 1
     x3248 x4687 7.3695388953208526e-07
     x3248 c_u_x5422_ 1
     x3249 x4687 1.4739077790641704e-07
     x3249 c_u_x5422_ 1
     x3250 x4687 1.8423847238302142e-05
     x3250 c_u_x5423_ 1
     x3250 c_u_x5424_ 1
     x3251 x4687 3.6847694476604274e-06
     x3251 c_u_x5424_ 1
     x3252 x4687 7.3695388953208526e-07
     x3252 c_u_x5424_ 1
     x3253 x4687 1.4739077790641704e-07
     x3253 c_u_x5424_ 1
     x3254 x4687 1.8423847238302142e-05
     x3254 c_u_x5425_ 1
     x3254 c_u_x5426_ 1
     x3255 x4687 3.6847694476604274e-06
     x3255 c_u_x5426_ 1
     x3256 x4687 7.3695388953208526e-07
     x3256 c_u_x5426_ 1
     x3257 x4687 0.001643407173656552
     x3257 c_u_x5427_ 1
     x3257 c_u_x5428_ 1
     x3258 x4687 0.0003286814347313103
     x3258 c_u_x5428_ 1
     x3259 x4687 6.5736286946262048e-05
     x3259 c_u_x5428_ 1
     x3260 x4687 1.8423847238302142e-05
     x3260 c_u_x5429_ 1
     x3260 c_u_x5430_ 1
     x3261 x4687 3.6847694476604274e-06
     x3261 c_u_x5430_ 1
     x3262 x4687 1.8423847238302142e-05
     x3262 c_u_x5431_ 1
     x3262 c_u_x5432_ 1
     x3263 x4687 3.6847694476604274e-06
     x3263 c_u_x5432_ 1
     x3264 x4687 7.3695388953208526e-07
     x3264 c_u_x5432_ 1
     x3265 x4687 1.8423847238302142e-05
     x3265 c_u_x5433_ 1
     x3265 c_u_x5434_ 1
     x3266 x4687 3.6847694476604274e-06
     x3266 c_u_x5434_ 1
     x3267 x4687 7.3695388953208526e-07
     x3267 c_u_x5434_ 1
     x3268 x4687 1.8423847238302142e-05
     x3268 c_u_x5435_ 1
     x3268 c_u_x5436_ 1
     x3269 x4687 3.6847694476604274e-06
     x3269 c_u_x5436_ 1
     x3270 x4687 0.00054166110880608321
     x3270 c_u_x5437_ 1
     x3271 x4687 0.00010833222176121661
     x3271 c_u_x5437_ 1
     x3272 x4687 2.1666444352243317e-05
     x3272 c_u_x5437_ 1
     x3273 x4687 4.3332888704486625e-06
     x3273 c_u_x5437_ 1
     x3274 x4687 8.6665777408973237e-07
     x3274 c_u_x5437_ 1
     x3275 x4687 1.7333155481794642e-07
     x3275 c_u_x5437_ 1
     x3276 x4687 3.466631096358928e-08
     x3276 c_u_x5437_ 1
     x3277 x4687 0.00054166110880608321
     x3277 c_u_x5438_ 1
     x3278 x4687 0.00010833222176121661
     x3278 c_u_x5438_ 1
     x3279 x4687 2.1666444352243317e-05
     x3279 c_u_x5438_ 1
     x3280 x4687 4.3332888704486625e-06
     x3280 c_u_x5438_ 1
     x3281 x4687 8.6665777408973237e-07
     x3281 c_u_x5438_ 1
     x3282 x4687 1.7333155481794642e-07
     x3282 c_u_x5438_ 1
     x3283 x4687 3.466631096358928e-08
     x3283 c_u_x5438_ 1
     x3284 x4687 6.9332621927178542e-09
     x3284 c_u_x5438_ 1
     x3285 x4687 0.0016249833264182498
     x3285 c_u_x5439_ 1
     x3285 c_u_x5440_ 1
     x3286 x4687 0.00032499666528364987
     x3286 c_u_x5440_ 1
     x3287 x4687 6.499933305672996e-05
     x3287 c_u_x5440_ 1
     x3288 x4687 1.299986661134599e-05
     x3288 c_u_x5440_ 1
     x3289 x4687 2.5999733222691973e-06
     x3289 c_u_x5440_ 1
     x3290 x4687 5.1999466445383942e-07
     x3290 c_u_x5440_ 1
     x3291 x4687 0.00054166110880608321
     x3291 c_u_x5441_ 1
     x3291 c_u_x5442_ 1
     x3292 x4687 0.00010833222176121661
     x3292 c_u_x5442_ 1
     x3293 x4687 2.1666444352243317e-05
     x3293 c_u_x5442_ 1
     x3294 x4687 4.3332888704486625e-06
     x3294 c_u_x5442_ 1
     x3295 x4687 8.6665777408973237e-07
     x3295 c_u_x5442_ 1
     x3296 x4687 1.7333155481794642e-07
     x3296 c_u_x5442_ 1
     x3297 x4687 0.00032499666528364987
     x3297 c_u_x5443_ 1
     x3298 x4687 6.499933305672996e-05
     x3298 c_u_x5443_ 1
     x3299 x4687 1.2999866611345988e-05
     x3299 c_u_x5443_ 1
     x3300 x4687 2.5999733222691973e-06
     x3300 c_u_x5443_ 1
     x3301 x4687 5.1999466445383932e-07
     x3301 c_u_x5443_ 1
     x3302 x4687 1.0399893289076785e-07
     x3302 c_u_x5443_ 1
     x3303 x4687 2.0799786578153564e-08
     x3303 c_u_x5443_ 1
     x3304 x4687 0.00054166110880608321
     x3304 c_u_x5444_ 1
     x3304 c_u_x5445_ 1
     x3305 x4687 0.00010833222176121661
     x3305 c_u_x5445_ 1
     x3306 x4687 0.00054166110880608321
     x3306 c_u_x5446_ 1
     x3307 x4687 0.00010833222176121661
     x3307 c_u_x5446_ 1
     x3308 x4687 2.1666444352243317e-05
     x3308 c_u_x5446_ 1
     x3309 x4687 4.3332888704486625e-06
     x3309 c_u_x5446_ 1
     x3310 x4687 8.6665777408973237e-07
     x3310 c_u_x5446_ 1
     x3311 x4687 1.7333155481794642e-07
     x3311 c_u_x5446_ 1
     x3312 x4687 3.466631096358928e-08
     x3312 c_u_x5446_ 1
     x3313 x4687 0.00054166110880608321
     x3313 c_u_x5447_ 1
     x3313 c_u_x5448_ 1
     x3314 x4687 0.00010833222176121661
     x3314 c_u_x5448_ 1
     x3315 x4687 2.1666444352243317e-05
     x3315 c_u_x5448_ 1
     x3316 x4687 4.3332888704486625e-06
     x3316 c_u_x5448_ 1
     x3317 x4687 0.00010833222176121664
     x3317 c_u_x5449_ 1
     x3318 x4687 2.1666444352243323e-05
     x3318 c_u_x5449_ 1
     x3319 x4687 4.3332888704486633e-06
     x3319 c_u_x5449_ 1
     x3320 x4687 8.6665777408973258e-07
     x3320 c_u_x5449_ 1
     x3321 x4687 1.7333155481794647e-07
     x3321 c_u_x5449_ 1
     x3322 x4687 3.4666310963589287e-08
     x3322 c_u_x5449_ 1
     x3323 x4687 6.9332621927178559e-09
     x3323 c_u_x5449_ 1
     x3324 x4687 1.386652438543571e-09
     x3324 c_u_x5449_ 1
     x3325 x4687 0.0010833222176121664
     x3325 c_u_x5450_ 1
     x3326 x4687 0.00021666444352243323
     x3326 c_u_x5450_ 1
     x3327 x4687 4.3332888704486633e-05
     x3327 c_u_x5450_ 1
     x3328 x4687 8.666577740897325e-06
     x3328 c_u_x5450_ 1
     x3329 x4687 1.7333155481794647e-06
     x3329 c_u_x5450_ 1
     x3330 x4687 3.4666310963589284e-07
     x3330 c_u_x5450_ 1
     x3331 x4687 0.0010833222176121664
     x3331 c_u_x5451_ 1
     x3332 x4687 0.00021666444352243323
     x3332 c_u_x5451_ 1
     x3333 x4687 4.3332888704486633e-05
     x3333 c_u_x5451_ 1
     x3334 x4687 8.666577740897325e-06
     x3334 c_u_x5451_ 1
     x3335 x4687 1.7333155481794647e-06
     x3335 c_u_x5451_ 1
     x3336 x4687 3.4666310963589284e-07
     x3336 c_u_x5451_ 1
     x3337 x4687 6.9332621927178561e-08
     x3337 c_u_x5451_ 1
     x3338 x4687 0.00032499666528364992
     x3338 c_u_x5452_ 1
     x3338 c_u_x5453_ 1
     x3339 x4687 6.4999333056729974e-05
     x3339 c_u_x5453_ 1
     x3340 x4687 1.299986661134599e-05
     x3340 c_u_x5453_ 1
     x3341 x4687 2.5999733222691978e-06
     x3341 c_u_x5453_ 1
     x3342 x4687 5.1999466445383942e-07
     x3342 c_u_x5453_ 1
     x3343 x4687 1.0399893289076786e-07
     x3343 c_u_x5453_ 1
     x3344 x4687 0.0010833222176121664
     x3344 c_u_x5454_ 1
     x3344 c_u_x5455_ 1
     x3345 x4687 0.00021666444352243323
     x3345 c_u_x5455_ 1
     x3346 x4687 4.3332888704486633e-05
     x3346 c_u_x5455_ 1
     x3347 x4687 8.666577740897325e-06
     x3347 c_u_x5455_ 1
     x3348 x4687 0.00054166110880608321
     x3348 c_u_x5456_ 1
     x3349 x4687 0.00010833222176121661
     x3349 c_u_x5456_ 1
     x3350 x4687 2.1666444352243317e-05
     x3350 c_u_x5456_ 1
     x3351 x4687 4.3332888704486625e-06
     x3351 c_u_x5456_ 1
     x3352 x4687 8.6665777408973237e-07
     x3352 c_u_x5456_ 1
     x3353 x4687 1.7333155481794642e-07
     x3353 c_u_x5456_ 1
     x3354 x4687 3.466631096358928e-08
     x3354 c_u_x5456_ 1
     x3355 x4687 6.9332621927178542e-09
     x3355 c_u_x5456_ 1
     x3356 x4687 0.00054166110880608321
     x3356 c_u_x5457_ 1
     x3356 c_u_x5458_ 1
     x3357 x4687 0.00010833222176121661
     x3357 c_u_x5458_ 1
     x3358 x4687 2.1666444352243317e-05
     x3358 c_u_x5458_ 1
     x3359 x4687 0.00054166110880608321
     x3359 c_u_x5459_ 1
     x3359 c_u_x5460_ 1
     x3360 x4687 0.00010833222176121661
     x3360 c_u_x5460_ 1
     x3361 x4687 0.00032499666528364992
     x3361 c_u_x5461_ 1
     x3362 x4687 6.4999333056729974e-05
     x3362 c_u_x5461_ 1
     x3363 x4687 1.299986661134599e-05
     x3363 c_u_x5461_ 1
     x3364 x4687 2.5999733222691978e-06
     x3364 c_u_x5461_ 1
     x3365 x4687 5.1999466445383942e-07
     x3365 c_u_x5461_ 1
     x3366 x4687 1.0399893289076786e-07
     x3366 c_u_x5461_ 1
     x3367 x4687 2.0799786578153567e-08
     x3367 c_u_x5461_ 1
     x3368 x4687 0.00010833222176121663
     x3368 c_u_x5462_ 1
     x3368 c_u_x5463_ 1
     x3369 x4687 2.166644435224332e-05
     x3369 c_u_x5463_ 1
     x3370 x4687 4.3332888704486633e-06
     x3370 c_u_x5463_ 1
     x3371 x4687 8.6665777408973248e-07
     x3371 c_u_x5463_ 1
     x3372 x4687 1.7333155481794645e-07
     x3372 c_u_x5463_ 1
     x3373 x4687 3.466631096358928e-08
     x3373 c_u_x5463_ 1
     x3374 x4687 6.9332621927178551e-09
     x3374 c_u_x5463_ 1
     x3375 x4687 1.3866524385435708e-09
     x3375 c_u_x5463_ 1
     x3376 x4687 0.00019499799917018992
     x3376 c_u_x5464_ 1
     x3377 x4687 3.8999599834037973e-05
     x3377 c_u_x5464_ 1
     x3378 x4687 7.7999199668075937e-06
     x3378 c_u_x5464_ 1
     x3379 x4687 1.5599839933615185e-06
     x3379 c_u_x5464_ 1
     x3380 x4687 3.1199679867230357e-07
     x3380 c_u_x5464_ 1
     x3381 x4687 6.2399359734460701e-08
     x3381 c_u_x5464_ 1
     x3382 x4687 1.2479871946892138e-08
     x3382 c_u_x5464_ 1
     x3383 x4687 2.495974389378427e-09
     x3383 c_u_x5464_ 1
     x3384 x4687 4.9919487787568535e-10
     x3384 c_u_x5464_ 1
     x3385 x4687 9.9838975575137036e-11
     x3385 c_u_x5464_ 1
     x3386 x4687 0.00032499666528364987
     x3386 c_u_x5465_ 1
     x3386 c_u_x5466_ 1
     x3387 x4687 6.499933305672996e-05
     x3387 c_u_x5466_ 1
     x3388 x4687 1.2999866611345988e-05
     x3388 c_u_x5466_ 1
     x3389 x4687 2.5999733222691973e-06
     x3389 c_u_x5466_ 1
     x3390 x4687 0.0010833222176121664
     x3390 c_u_x5467_ 1
     x3390 c_u_x5468_ 1
     x3391 x4687 0.00021666444352243323
     x3391 c_u_x5468_ 1
     x3392 x4687 4.3332888704486633e-05
     x3392 c_u_x5468_ 1
     x3393 x4687 8.666577740897325e-06
     x3393 c_u_x5468_ 1
     x3394 x4687 1.7333155481794647e-06
     x3394 c_u_x5468_ 1
     x3395 x4687 3.4666310963589284e-07
     x3395 c_u_x5468_ 1
     x3396 x4687 6.9332621927178561e-08
     x3396 c_u_x5468_ 1
     x3397 x4687 1.3866524385435708e-08
     x3397 c_u_x5468_ 1
     x3398 x4687 0.00021666444352243326
     x3398 c_u_x5469_ 1
     x3399 x4687 4.333288870448664e-05
     x3399 c_u_x5469_ 1
     x3400 x4687 0.00054166110880608321
     x3400 c_u_x5470_ 1
     x3400 c_u_x5471_ 1
     x3401 x4687 0.00010833222176121661
     x3401 c_u_x5471_ 1
     x3402 x4687 2.1666444352243317e-05
     x3402 c_u_x5471_ 1
     x3403 x4687 4.3332888704486625e-06
     x3403 c_u_x5471_ 1
     x3404 x4687 8.6665777408973237e-07
     x3404 c_u_x5471_ 1
     x3405 x4687 0.00032499666528364987
     x3405 c_u_x5472_ 1
     x3406 x4687 6.499933305672996e-05
     x3406 c_u_x5472_ 1
     x3407 x4687 1.2999866611345988e-05
     x3407 c_u_x5472_ 1
     x3408 x4687 2.5999733222691973e-06
     x3408 c_u_x5472_ 1
     x3409 x4687 5.1999466445383932e-07
     x3409 c_u_x5472_ 1
     x3410 x4687 1.0399893289076785e-07
     x3410 c_u_x5472_ 1
     x3411 x4687 2.0799786578153564e-08
     x3411 c_u_x5472_ 1
     x3412 x4687 0.00021666444352243326
     x3412 c_u_x5473_ 1
     x3413 x4687 4.333288870448664e-05
     x3413 c_u_x5473_ 1
     x3414 x4687 0.0016249833264182498
     x3414 c_u_x5474_ 1
     x3414 c_u_x5475_ 1
     x3415 x4687 0.00032499666528364987
     x3415 c_u_x5475_ 1
     x3416 x4687 6.499933305672996e-05
     x3416 c_u_x5475_ 1
     x3417 x4687 1.299986661134599e-05
     x3417 c_u_x5475_ 1
     x3418 x4687 2.5999733222691973e-06
     x3418 c_u_x5475_ 1
     x3419 x4687 5.1999466445383942e-07
     x3419 c_u_x5475_ 1
     x3420 x4687 1.0399893289076785e-07
     x3420 c_u_x5475_ 1
     x3421 x4687 0.00054166110880608321
     x3421 c_u_x5476_ 1
     x3421 c_u_x5477_ 1
     x3422 x4687 0.00010833222176121661
     x3422 c_u_x5477_ 1
     x3423 x4687 2.1666444352243317e-05
     x3423 c_u_x5477_ 1
     x3424 x4687 4.3332888704486625e-06
     x3424 c_u_x5477_ 1
     x3425 x4687 8.6665777408973237e-07
     x3425 c_u_x5477_ 1
     x3426 x4687 0.00054166110880608321
     x3426 c_u_x5478_ 1
     x3427 x4687 0.00010833222176121661
     x3427 c_u_x5478_ 1
     x3428 x4687 2.1666444352243317e-05
     x3428 c_u_x5478_ 1
     x3429 x4687 4.3332888704486625e-06
     x3429 c_u_x5478_ 1
     x3430 x4687 8.6665777408973237e-07
     x3430 c_u_x5478_ 1
     x3431 x4687 1.7333155481794642e-07
     x3431 c_u_x5478_ 1
     x3432 x4687 0.0010833222176121664
     x3432 c_u_x5479_ 1
     x3432 c_u_x5480_ 1
     x3433 x4687 0.00021666444352243323
     x3433 c_u_x5480_ 1
     x3434 x4687 4.3332888704486633e-05
     x3434 c_u_x5480_ 1
     x3435 x4687 8.666577740897325e-06
     x3435 c_u_x5480_ 1
     x3436 x4687 1.7333155481794647e-06
     x3436 c_u_x5480_ 1
     x3437 x4687 0.00054166110880608321
     x3437 c_u_x5481_ 1
     x3438 x4687 0.00010833222176121661
     x3438 c_u_x5481_ 1
     x3439 x4687 0.00054166110880608321
     x3439 c_u_x5482_ 1
     x3439 c_u_x5483_ 1
     x3440 x4687 0.00010833222176121661
     x3440 c_u_x5483_ 1
     x3441 x4687 2.1666444352243317e-05
     x3441 c_u_x5483_ 1
     x3442 x4687 4.3332888704486625e-06
     x3442 c_u_x5483_ 1
     x3443 x4687 0.00032499666528364987
     x3443 c_u_x5484_ 1
     x3444 x4687 6.499933305672996e-05
     x3444 c_u_x5484_ 1
     x3445 x4687 1.2999866611345988e-05
     x3445 c_u_x5484_ 1
     x3446 x4687 2.5999733222691973e-06
     x3446 c_u_x5484_ 1
     x3447 x4687 5.1999466445383932e-07
     x3447 c_u_x5484_ 1
     x3448 x4687 0.0010833222176121664
     x3448 c_u_x5485_ 1
     x3448 c_u_x5486_ 1
     x3449 x4687 0.00021666444352243323
     x3449 c_u_x5486_ 1
     x3450 x4687 4.3332888704486633e-05
     x3450 c_u_x5486_ 1
     x3451 x4687 8.666577740897325e-06
     x3451 c_u_x5486_ 1
     x3452 x4687 1.7333155481794647e-06
     x3452 c_u_x5486_ 1
     x3453 x4687 3.4666310963589284e-07
     x3453 c_u_x5486_ 1
     x3454 x4687 0.0010833222176121664
     x3454 c_u_x5487_ 1
     x3454 c_u_x5488_ 1
     x3455 x4687 0.00021666444352243323
     x3455 c_u_x5488_ 1
     x3456 x4687 4.3332888704486633e-05
     x3456 c_u_x5488_ 1
     x3457 x4687 8.666577740897325e-06
     x3457 c_u_x5488_ 1
     x3458 x4687 0.00054166110880608321
     x3458 c_u_x5489_ 1
     x3458 c_u_x5490_ 1
     x3459 x4687 0.00010833222176121661
     x3459 c_u_x5490_ 1
     x3460 x4687 2.1666444352243317e-05
     x3460 c_u_x5490_ 1
     x3461 x4687 4.3332888704486625e-06
     x3461 c_u_x5490_ 1
     x3462 x4687 8.6665777408973237e-07
     x3462 c_u_x5490_ 1
     x3463 x4687 1.7333155481794642e-07
     x3463 c_u_x5490_ 1
     x3464 x4687 3.466631096358928e-08
     x3464 c_u_x5490_ 1
     x3465 x4687 6.9332621927178542e-09
     x3465 c_u_x5490_ 1
     x3466 x4687 1.3866524385435706e-09
     x3466 c_u_x5490_ 1
     x3467 x4687 0.00010833222176121664
     x3467 c_u_x5491_ 1
     x3467 c_u_x5492_ 1
     x3468 x4687 2.1666444352243323e-05
     x3468 c_u_x5492_ 1
     x3469 x4687 4.3332888704486633e-06
     x3469 c_u_x5492_ 1
     x3470 x4687 8.6665777408973258e-07
     x3470 c_u_x5492_ 1
     x3471 x4687 1.7333155481794647e-07
     x3471 c_u_x5492_ 1
     x3472 x4687 3.4666310963589287e-08
     x3472 c_u_x5492_ 1
     x3473 x4687 0.00054166110880608321
     x3473 c_u_x5493_ 1
     x3473 c_u_x5494_ 1
     x3474 x4687 0.00010833222176121661
     x3474 c_u_x5494_ 1
     x3475 x4687 2.1666444352243317e-05
     x3475 c_u_x5494_ 1
     x3476 x4687 4.3332888704486625e-06
     x3476 c_u_x5494_ 1
     x3477 x4687 0.00021666444352243328
     x3477 c_u_x5495_ 1
     x3478 x4687 4.3332888704486647e-05
     x3478 c_u_x5495_ 1
     x3479 x4687 8.6665777408973267e-06
     x3479 c_u_x5495_ 1
     x3480 x4687 1.7333155481794652e-06
     x3480 c_u_x5495_ 1
     x3481 x4687 3.4666310963589295e-07
     x3481 c_u_x5495_ 1
     x3482 x4687 6.9332621927178574e-08
     x3482 c_u_x5495_ 1
     x3483 x4687 1.3866524385435712e-08
     x3483 c_u_x5495_ 1
     x3484 x4687 0.0016249833264182498
     x3484 c_u_x5496_ 1
     x3484 c_u_x5497_ 1
     x3485 x4687 0.00032499666528364987
     x3485 c_u_x5497_ 1
     x3486 x4687 6.499933305672996e-05
     x3486 c_u_x5497_ 1
     x3487 x4687 1.299986661134599e-05
     x3487 c_u_x5497_ 1
     x3488 x4687 2.5999733222691973e-06
     x3488 c_u_x5497_ 1
     x3489 x4687 5.1999466445383942e-07
     x3489 c_u_x5497_ 1
     x3490 x4687 1.0399893289076785e-07
     x3490 c_u_x5497_ 1
     x3491 x4687 0.0010833222176121664
     x3491 c_u_x5498_ 1
     x3492 x4687 0.00021666444352243323
     x3492 c_u_x5498_ 1
     x3493 x4687 4.3332888704486633e-05
     x3493 c_u_x5498_ 1
     x3494 x4687 8.666577740897325e-06
     x3494 c_u_x5498_ 1
     x3495 x4687 1.7333155481794647e-06
     x3495 c_u_x5498_ 1
     x3496 x4687 3.4666310963589284e-07
     x3496 c_u_x5498_ 1
     x3497 x4687 6.9332621927178561e-08
     x3497 c_u_x5498_ 1
     x3498 x4687 0.00021666444352243326
     x3498 c_u_x5499_ 1
     x3499 x4687 4.333288870448664e-05
     x3499 c_u_x5499_ 1
     x3500 x4687 8.6665777408973267e-06
     x3500 c_u_x5499_ 1
     x3501 x4687 1.733315548179465e-06
     x3501 c_u_x5499_ 1
     x3502 x4687 3.466631096358929e-07
     x3502 c_u_x5499_ 1
     x3503 x4687 6.9332621927178561e-08
     x3503 c_u_x5499_ 1
     x3504 x4687 0.0016249833264182498
     x3504 c_u_x5500_ 1
     x3504 c_u_x5501_ 1
     x3505 x4687 0.00032499666528364987
     x3505 c_u_x5501_ 1
     x3506 x4687 6.499933305672996e-05
     x3506 c_u_x5501_ 1
     x3507 x4687 0.00021666444352243328
     x3507 c_u_x5502_ 1
     x3507 c_u_x5503_ 1
     x3508 x4687 4.3332888704486647e-05
     x3508 c_u_x5503_ 1
     x3509 x4687 8.6665777408973267e-06
     x3509 c_u_x5503_ 1
     x3510 x4687 1.7333155481794652e-06
     x3510 c_u_x5503_ 1
     x3511 x4687 3.4666310963589295e-07
     x3511 c_u_x5503_ 1
     x3512 x4687 6.9332621927178574e-08
     x3512 c_u_x5503_ 1
     x3513 x4687 1.3866524385435712e-08
     x3513 c_u_x5503_ 1
     x3514 x4687 0.00054166110880608321
     x3514 c_u_x5504_ 1
     x3514 c_u_x5505_ 1
     x3515 x4687 0.00010833222176121661
     x3515 c_u_x5505_ 1
     x3516 x4687 2.1666444352243317e-05
     x3516 c_u_x5505_ 1
     x3517 x4687 4.3332888704486625e-06
     x3517 c_u_x5505_ 1
     x3518 x4687 8.6665777408973237e-07
     x3518 c_u_x5505_ 1
     x3519 x4687 1.7333155481794642e-07
     x3519 c_u_x5505_ 1
     x3520 x4687 3.466631096358928e-08
     x3520 c_u_x5505_ 1
     x3521 x4687 0.0010833222176121664
     x3521 c_u_x5506_ 1
     x3521 c_u_x5507_ 1
     x3522 x4687 0.00021666444352243323
     x3522 c_u_x5507_ 1
     x3523 x4687 4.3332888704486633e-05
     x3523 c_u_x5507_ 1
     x3524 x4687 8.666577740897325e-06
     x3524 c_u_x5507_ 1
     x3525 x4687 0.00021666444352243328
     x3525 c_u_x5508_ 1
     x3525 c_u_x5509_ 1
     x3526 x4687 4.3332888704486647e-05
     x3526 c_u_x5509_ 1
     x3527 x4687 8.6665777408973267e-06
     x3527 c_u_x5509_ 1
     x3528 x4687 1.7333155481794652e-06
     x3528 c_u_x5509_ 1
     x3529 x4687 3.4666310963589295e-07
     x3529 c_u_x5509_ 1
     x3530 x4687 6.9332621927178574e-08
     x3530 c_u_x5509_ 1
     x3531 x4687 0.00054166110880608321
     x3531 c_u_x5510_ 1
     x3532 x4687 0.00010833222176121661
     x3532 c_u_x5510_ 1
     x3533 x4687 2.1666444352243317e-05
     x3533 c_u_x5510_ 1
     x3534 x4687 4.3332888704486625e-06
     x3534 c_u_x5510_ 1
     x3535 x4687 8.6665777408973237e-07
     x3535 c_u_x5510_ 1
     x3536 x4687 0.00054166110880608321
     x3536 c_u_x5511_ 1
     x3536 c_u_x5512_ 1
     x3537 x4687 0.00010833222176121661
     x3537 c_u_x5512_ 1
     x3538 x4687 2.1666444352243317e-05
     x3538 c_u_x5512_ 1
     x3539 x4687 4.3332888704486625e-06
     x3539 c_u_x5512_ 1
     x3540 x4687 0.0010833222176121664
     x3540 c_u_x5513_ 1
     x3540 c_u_x5514_ 1
     x3541 x4687 0.00021666444352243323
     x3541 c_u_x5514_ 1
     x3542 x4687 0.0010833222176121664
     x3542 c_u_x5515_ 1
     x3543 x4687 0.00021666444352243323
     x3543 c_u_x5515_ 1
     x3544 x4687 4.3332888704486633e-05
     x3544 c_u_x5515_ 1
     x3545 x4687 8.666577740897325e-06
     x3545 c_u_x5515_ 1
     x3546 x4687 1.7333155481794647e-06
     x3546 c_u_x5515_ 1
     x3547 x4687 3.4666310963589284e-07
     x3547 c_u_x5515_ 1
     x3548 x4687 6.9332621927178561e-08
     x3548 c_u_x5515_ 1
     x3549 x4687 1.3866524385435708e-08
     x3549 c_u_x5515_ 1
     x3550 x4687 2.7733048770871411e-09
     x3550 c_u_x5515_ 1
     x3551 x4687 0.0010833222176121664
     x3551 c_u_x5516_ 1
     x3551 c_u_x5517_ 1
     x3552 x4687 0.00021666444352243323
     x3552 c_u_x5517_ 1
     x3553 x4687 4.3332888704486633e-05
     x3553 c_u_x5517_ 1
     x3554 x4687 8.666577740897325e-06
     x3554 c_u_x5517_ 1
     x3555 x4687 1.7333155481794647e-06
     x3555 c_u_x5517_ 1
     x3556 x4687 3.4666310963589284e-07
     x3556 c_u_x5517_ 1
     x3557 x4687 0.0010833222176121664
     x3557 c_u_x5518_ 1
     x3557 c_u_x5519_ 1
     x3558 x4687 0.00021666444352243323
     x3558 c_u_x5519_ 1
     x3559 x4687 4.3332888704486633e-05
     x3559 c_u_x5519_ 1
     x3560 x4687 8.666577740897325e-06
     x3560 c_u_x5519_ 1
     x3561 x4687 1.7333155481794647e-06
     x3561 c_u_x5519_ 1
     x3562 x4687 0.00032499666528364987
     x3562 c_u_x5520_ 1
     x3563 x4687 6.499933305672996e-05
     x3563 c_u_x5520_ 1
     x3564 x4687 1.2999866611345988e-05
     x3564 c_u_x5520_ 1
     x3565 x4687 2.5999733222691973e-06
     x3565 c_u_x5520_ 1
     x3566 x4687 5.1999466445383932e-07
     x3566 c_u_x5520_ 1
     x3567 x4687 1.0399893289076785e-07
     x3567 c_u_x5520_ 1
     x3568 x4687 2.0799786578153564e-08
     x3568 c_u_x5520_ 1
     x3569 x4687 4.1599573156307119e-09
     x3569 c_u_x5520_ 1
     x3570 x4687 8.3199146312614221e-10
     x3570 c_u_x5520_ 1
     x3571 x4687 1.6639829262522841e-10
     x3571 c_u_x5520_ 1
     x3572 x4687 0.00021666444352243326
     x3572 c_u_x5521_ 1
     x3573 x4687 4.333288870448664e-05
     x3573 c_u_x5521_ 1
     x3574 x4687 8.6665777408973267e-06
     x3574 c_u_x5521_ 1
     x3575 x4687 1.733315548179465e-06
     x3575 c_u_x5521_ 1
     x3576 x4687 3.466631096358929e-07
     x3576 c_u_x5521_ 1
     x3577 x4687 0.00043332888704486656
     x3577 c_u_x5522_ 1
     x3578 x4687 8.6665777408973294e-05
     x3578 c_u_x5522_ 1
     x3579 x4687 1.7333155481794653e-05
     x3579 c_u_x5522_ 1
     x3580 x4687 3.4666310963589303e-06
     x3580 c_u_x5522_ 1
     x3581 x4687 6.933262192717859e-07
     x3581 c_u_x5522_ 1
     x3582 x4687 1.3866524385435715e-07
     x3582 c_u_x5522_ 1
     x3583 x4687 2.7733048770871424e-08
     x3583 c_u_x5522_ 1
     x3584 x4687 5.5466097541742839e-09
     x3584 c_u_x5522_ 1
     x3585 x4687 1.1093219508348565e-09
     x3585 c_u_x5522_ 1
     x3586 x4687 0.00054166110880608321
     x3586 c_u_x5523_ 1
     x3586 c_u_x5524_ 1
     x3587 x4687 0.00010833222176121661
     x3587 c_u_x5524_ 1
     x3588 x4687 2.1666444352243317e-05
     x3588 c_u_x5524_ 1
     x3589 x4687 4.3332888704486625e-06
     x3589 c_u_x5524_ 1
     x3590 x4687 8.6665777408973237e-07
     x3590 c_u_x5524_ 1
     x3591 x4687 0.00054166110880608321
     x3591 c_u_x5525_ 1
     x3591 c_u_x5526_ 1
     x3592 x4687 0.00010833222176121661
     x3592 c_u_x5526_ 1
     x3593 x4687 2.1666444352243317e-05
     x3593 c_u_x5526_ 1
     x3594 x4687 4.3332888704486625e-06
     x3594 c_u_x5526_ 1
     x3595 x4687 8.6665777408973237e-07
     x3595 c_u_x5526_ 1
     x3596 x4687 0.00054166110880608321
     x3596 c_u_x5527_ 1
     x3596 c_u_x5528_ 1
     x3597 x4687 0.00010833222176121661
     x3597 c_u_x5528_ 1
     x3598 x4687 2.1666444352243317e-05
     x3598 c_u_x5528_ 1
     x3599 x4687 4.3332888704486625e-06
     x3599 c_u_x5528_ 1
     x3600 x4687 8.6665777408973237e-07
     x3600 c_u_x5528_ 1
     x3601 x4687 1.7333155481794642e-07
     x3601 c_u_x5528_ 1
     x3602 x4687 3.466631096358928e-08
     x3602 c_u_x5528_ 1
     x3603 x4687 6.9332621927178542e-09
     x3603 c_u_x5528_ 1
     x3604 x4687 1.3866524385435706e-09
     x3604 c_u_x5528_ 1
     x3605 x4687 0.00054166110880608321
     x3605 c_u_x5529_ 1
     x3605 c_u_x5530_ 1
     x3606 x4687 0.00010833222176121661
     x3606 c_u_x5530_ 1
     x3607 x4687 2.1666444352243317e-05
     x3607 c_u_x5530_ 1
     x3608 x4687 4.3332888704486625e-06
     x3608 c_u_x5530_ 1
     x3609 x4687 8.6665777408973237e-07
     x3609 c_u_x5530_ 1
     x3610 x4687 1.7333155481794642e-07
     x3610 c_u_x5530_ 1
     x3611 x4687 3.466631096358928e-08
     x3611 c_u_x5530_ 1
     x3612 x4687 0.0010833222176121664
     x3612 c_u_x5531_ 1
     x3612 c_u_x5532_ 1
     x3613 x4687 0.00021666444352243323
     x3613 c_u_x5532_ 1
     x3614 x4687 4.3332888704486633e-05
     x3614 c_u_x5532_ 1
     x3615 x4687 8.666577740897325e-06
     x3615 c_u_x5532_ 1
     x3616 x4687 1.7333155481794647e-06
     x3616 c_u_x5532_ 1
     x3617 x4687 0.00010833222176121663
     x3617 c_u_x5533_ 1
     x3617 c_u_x5534_ 1
     x3618 x4687 2.166644435224332e-05
     x3618 c_u_x5534_ 1
     x3619 x4687 4.3332888704486633e-06
     x3619 c_u_x5534_ 1
     x3620 x4687 8.6665777408973248e-07
     x3620 c_u_x5534_ 1
     x3621 x4687 1.7333155481794645e-07
     x3621 c_u_x5534_ 1
     x3622 x4687 3.466631096358928e-08
     x3622 c_u_x5534_ 1
     x3623 x4687 6.9332621927178551e-09
     x3623 c_u_x5534_ 1
     x3624 x4687 0.00054166110880608321
     x3624 c_u_x5535_ 1
     x3624 c_u_x5536_ 1
     x3625 x4687 0.00010833222176121661
     x3625 c_u_x5536_ 1
     x3626 x4687 2.1666444352243317e-05
     x3626 c_u_x5536_ 1
     x3627 x4687 0.00054166110880608321
     x3627 c_u_x5537_ 1
     x3627 c_u_x5538_ 1
     x3628 x4687 0.00010833222176121661
     x3628 c_u_x5538_ 1
     x3629 x4687 2.1666444352243317e-05
     x3629 c_u_x5538_ 1
     x3630 x4687 4.3332888704486625e-06
     x3630 c_u_x5538_ 1
     x3631 x4687 0.0010833222176121664
     x3631 c_u_x5539_ 1
     x3631 c_u_x5540_ 1
     x3632 x4687 0.00021666444352243323
     x3632 c_u_x5540_ 1
     x3633 x4687 4.3332888704486633e-05
     x3633 c_u_x5540_ 1
     x3634 x4687 8.666577740897325e-06
     x3634 c_u_x5540_ 1
     x3635 x4687 1.7333155481794647e-06
     x3635 c_u_x5540_ 1
     x3636 x4687 3.4666310963589284e-07
     x3636 c_u_x5540_ 1
     x3637 x4687 0.00054166110880608321
     x3637 c_u_x5541_ 1
     x3637 c_u_x5542_ 1
     x3638 x4687 0.00010833222176121661
     x3638 c_u_x5542_ 1
     x3639 x4687 2.1666444352243317e-05
     x3639 c_u_x5542_ 1
     x3640 x4687 4.3332888704486625e-06
     x3640 c_u_x5542_ 1
     x3641 x4687 8.6665777408973237e-07
     x3641 c_u_x5542_ 1
     x3642 x4687 0.00021666444352243326
     x3642 c_u_x5543_ 1
     x3643 x4687 4.333288870448664e-05
     x3643 c_u_x5543_ 1
     x3644 x4687 8.6665777408973267e-06
     x3644 c_u_x5543_ 1
     x3645 x4687 1.733315548179465e-06
     x3645 c_u_x5543_ 1
     x3646 x4687 0.00021666444352243326
     x3646 c_u_x5544_ 1
     x3647 x4687 4.333288870448664e-05
     x3647 c_u_x5544_ 1
     x3648 x4687 8.6665777408973267e-06
     x3648 c_u_x5544_ 1
     x3649 x4687 1.733315548179465e-06
     x3649 c_u_x5544_ 1
     x3650 x4687 3.466631096358929e-07
     x3650 c_u_x5544_ 1
     x3651 x4687 6.9332621927178561e-08
     x3651 c_u_x5544_ 1
     x3652 x4687 1.386652438543571e-08
     x3652 c_u_x5544_ 1
     x3653 x4687 0.0010833222176121664
     x3653 c_u_x5545_ 1
     x3653 c_u_x5546_ 1
     x3654 x4687 0.00021666444352243323
     x3654 c_u_x5546_ 1
     x3655 x4687 4.3332888704486633e-05
     x3655 c_u_x5546_ 1
     x3656 x4687 8.666577740897325e-06
     x3656 c_u_x5546_ 1
     x3657 x4687 1.7333155481794647e-06
     x3657 c_u_x5546_ 1
     x3658 x4687 0.0016249833264182498
     x3658 c_u_x5547_ 1
     x3658 c_u_x5548_ 1
     x3659 x4687 0.00032499666528364987
     x3659 c_u_x5548_ 1
     x3660 x4687 6.499933305672996e-05
     x3660 c_u_x5548_ 1
     x3661 x4687 1.299986661134599e-05
     x3661 c_u_x5548_ 1
     x3662 x4687 2.5999733222691973e-06
     x3662 c_u_x5548_ 1
     x3663 x4687 5.1999466445383942e-07
     x3663 c_u_x5548_ 1
     x3664 x4687 1.0399893289076785e-07
     x3664 c_u_x5548_ 1
     x3665 x4687 2.0799786578153567e-08
     x3665 c_u_x5548_ 1
     x3666 x4687 0.00054166110880608321
     x3666 c_u_x5549_ 1
     x3666 c_u_x5550_ 1
     x3667 x4687 0.00010833222176121661
     x3667 c_u_x5550_ 1
     x3668 x4687 2.1666444352243317e-05
     x3668 c_u_x5550_ 1
     x3669 x4687 4.3332888704486625e-06
     x3669 c_u_x5550_ 1
     x3670 x4687 8.6665777408973237e-07
     x3670 c_u_x5550_ 1
     x3671 x4687 1.7333155481794642e-07
     x3671 c_u_x5550_ 1
     x3672 x4687 3.466631096358928e-08
     x3672 c_u_x5550_ 1
     x3673 x4687 0.00010833222176121664
     x3673 c_u_x5551_ 1
     x3673 c_u_x5552_ 1
     x3674 x4687 2.1666444352243323e-05
     x3674 c_u_x5552_ 1
     x3675 x4687 4.3332888704486633e-06
     x3675 c_u_x5552_ 1
     x3676 x4687 8.6665777408973258e-07
     x3676 c_u_x5552_ 1
     x3677 x4687 1.7333155481794647e-07
     x3677 c_u_x5552_ 1
     x3678 x4687 3.4666310963589287e-08
     x3678 c_u_x5552_ 1
     x3679 x4687 6.9332621927178559e-09
     x3679 c_u_x5552_ 1
     x3680 x4687 0.00010833222176121663
     x3680 c_u_x5553_ 1
     x3681 x4687 2.166644435224332e-05
     x3681 c_u_x5553_ 1
     x3682 x4687 4.3332888704486633e-06
     x3682 c_u_x5553_ 1
     x3683 x4687 8.6665777408973248e-07
     x3683 c_u_x5553_ 1
     x3684 x4687 0.00054166110880608321
     x3684 c_u_x5554_ 1
     x3684 c_u_x5555_ 1
     x3685 x4687 0.00010833222176121661
     x3685 c_u_x5555_ 1
     x3686 x4687 2.1666444352243317e-05
     x3686 c_u_x5555_ 1
     x3687 x4687 0.00054166110880608321
     x3687 c_u_x5556_ 1
     x3687 c_u_x5557_ 1
     x3688 x4687 0.00010833222176121661
     x3688 c_u_x5557_ 1
     x3689 x4687 2.1666444352243317e-05
     x3689 c_u_x5557_ 1
     x3690 x4687 4.3332888704486625e-06
     x3690 c_u_x5557_ 1
     x3691 x4687 8.6665777408973237e-07
     x3691 c_u_x5557_ 1
     x3692 x4687 1.7333155481794642e-07
     x3692 c_u_x5557_ 1
     x3693 x4687 0.0010833222176121664
     x3693 c_u_x5558_ 1
     x3693 c_u_x5559_ 1
     x3694 x4687 0.00021666444352243323
     x3694 c_u_x5559_ 1
     x3695 x4687 0.0010833222176121664
     x3695 c_u_x5560_ 1
     x3695 c_u_x5561_ 1
     x3696 x4687 0.00021666444352243323
     x3696 c_u_x5561_ 1
     x3697 x4687 4.3332888704486633e-05
     x3697 c_u_x5561_ 1
     x3698 x4687 0.00054166110880608321
     x3698 c_u_x5562_ 1
     x3699 x4687 0.00010833222176121661
     x3699 c_u_x5562_ 1
     x3700 x4687 2.1666444352243317e-05
     x3700 c_u_x5562_ 1
     x3701 x4687 4.3332888704486625e-06
     x3701 c_u_x5562_ 1
     x3702 x4687 8.6665777408973237e-07
     x3702 c_u_x5562_ 1
     x3703 x4687 1.7333155481794642e-07
     x3703 c_u_x5562_ 1
     x3704 x4687 3.466631096358928e-08
     x3704 c_u_x5562_ 1
     x3705 x4687 6.9332621927178542e-09
     x3705 c_u_x5562_ 1
     x3706 x4687 1.3866524385435706e-09
     x3706 c_u_x5562_ 1
     x3707 x4687 2.7733048770871407e-10
     x3707 c_u_x5562_ 1
     x3708 x4687 0.00054166110880608321
     x3708 c_u_x5563_ 1
     x3708 c_u_x5564_ 1
     x3709 x4687 0.00010833222176121661
     x3709 c_u_x5564_ 1
     x3710 x4687 2.1666444352243317e-05
     x3710 c_u_x5564_ 1
     x3711 x4687 4.3332888704486625e-06
     x3711 c_u_x5564_ 1
     x3712 x4687 8.6665777408973237e-07
     x3712 c_u_x5564_ 1
     x3713 x4687 1.7333155481794642e-07
     x3713 c_u_x5564_ 1
     x3714 x4687 0.00054166110880608321
     x3714 c_u_x5565_ 1
     x3714 c_u_x5566_ 1
     x3715 x4687 0.00010833222176121661
     x3715 c_u_x5566_ 1
     x3716 x4687 2.1666444352243317e-05
     x3716 c_u_x5566_ 1
     x3717 x4687 4.3332888704486625e-06
     x3717 c_u_x5566_ 1
     x3718 x4687 8.6665777408973237e-07
     x3718 c_u_x5566_ 1
     x3719 x4687 1.7333155481794642e-07
     x3719 c_u_x5566_ 1
     x3720 x4687 0.0010833222176121664
     x3720 c_u_x5567_ 1
     x3720 c_u_x5568_ 1
     x3721 x4687 0.00021666444352243323
     x3721 c_u_x5568_ 1
     x3722 x4687 4.3332888704486633e-05
     x3722 c_u_x5568_ 1
     x3723 x4687 8.666577740897325e-06
     x3723 c_u_x5568_ 1
     x3724 x4687 1.7333155481794647e-06
     x3724 c_u_x5568_ 1
     x3725 x4687 3.4666310963589284e-07
     x3725 c_u_x5568_ 1
     x3726 x4687 6.9332621927178561e-08
     x3726 c_u_x5568_ 1
     x3727 x4687 0.00054166110880608321
     x3727 c_u_x5569_ 1
     x3728 x4687 0.00010833222176121661
     x3728 c_u_x5569_ 1
     x3729 x4687 2.1666444352243317e-05
     x3729 c_u_x5569_ 1
     x3730 x4687 4.3332888704486625e-06
     x3730 c_u_x5569_ 1
     x3731 x4687 8.6665777408973237e-07
     x3731 c_u_x5569_ 1
     x3732 x4687 1.7333155481794642e-07
     x3732 c_u_x5569_ 1
     x3733 x4687 3.466631096358928e-08
     x3733 c_u_x5569_ 1
     x3734 x4687 0.00021666444352243328
     x3734 c_u_x5570_ 1
     x3734 c_u_x5571_ 1
     x3735 x4687 4.3332888704486647e-05
     x3735 c_u_x5571_ 1
     x3736 x4687 8.6665777408973267e-06
     x3736 c_u_x5571_ 1
     x3737 x4687 1.7333155481794652e-06
     x3737 c_u_x5571_ 1
     x3738 x4687 3.4666310963589295e-07
     x3738 c_u_x5571_ 1
     x3739 x4687 6.9332621927178574e-08
     x3739 c_u_x5571_ 1
     x3740 x4687 1.3866524385435712e-08
     x3740 c_u_x5571_ 1
     x3741 x4687 2.7733048770871419e-09
     x3741 c_u_x5571_ 1
     x3742 x4687 0.00054166110880608321
     x3742 c_u_x5572_ 1
     x3742 c_u_x5573_ 1
     x3743 x4687 0.00010833222176121661
     x3743 c_u_x5573_ 1
     x3744 x4687 2.1666444352243317e-05
     x3744 c_u_x5573_ 1
     x3745 x4687 4.3332888704486625e-06
     x3745 c_u_x5573_ 1
     x3746 x4687 8.6665777408973237e-07
     x3746 c_u_x5573_ 1
     x3747 x4687 1.7333155481794642e-07
     x3747 c_u_x5573_ 1
     x3748 x4687 3.466631096358928e-08
     x3748 c_u_x5573_ 1
     x3749 x4687 0.00054166110880608321
     x3749 c_u_x5574_ 1
     x3749 c_u_x5575_ 1
     x3750 x4687 0.00010833222176121661
     x3750 c_u_x5575_ 1
     x3751 x4687 2.1666444352243317e-05
     x3751 c_u_x5575_ 1
     x3752 x4687 4.3332888704486625e-06
     x3752 c_u_x5575_ 1
     x3753 x4687 8.6665777408973237e-07
     x3753 c_u_x5575_ 1
     x3754 x4687 1.7333155481794642e-07
     x3754 c_u_x5575_ 1
     x3755 x4687 0.00054166110880608321
     x3755 c_u_x5576_ 1
     x3755 c_u_x5577_ 1
     x3756 x4687 0.00010833222176121661
     x3756 c_u_x5577_ 1
     x3757 x4687 2.1666444352243317e-05
     x3757 c_u_x5577_ 1
     x3758 x4687 4.3332888704486625e-06
     x3758 c_u_x5577_ 1
     x3759 x4687 8.6665777408973237e-07
     x3759 c_u_x5577_ 1
     x3760 x4687 1.7333155481794642e-07
     x3760 c_u_x5577_ 1
     x3761 x4687 3.466631096358928e-08
     x3761 c_u_x5577_ 1
     x3762 x4687 0.0016249833264182498
     x3762 c_u_x5578_ 1
     x3763 x4687 0.00032499666528364987
     x3763 c_u_x5578_ 1
     x3764 x4687 6.499933305672996e-05
     x3764 c_u_x5578_ 1
     x3765 x4687 1.299986661134599e-05
     x3765 c_u_x5578_ 1
     x3766 x4687 2.5999733222691973e-06
     x3766 c_u_x5578_ 1
     x3767 x4687 5.1999466445383942e-07
     x3767 c_u_x5578_ 1
     x3768 x4687 1.0399893289076785e-07
     x3768 c_u_x5578_ 1
     x3769 x4687 2.0799786578153567e-08
     x3769 c_u_x5578_ 1
     x3770 x4687 0.0010833222176121664
     x3770 c_u_x5579_ 1
     x3770 c_u_x5580_ 1
     x3771 x4687 0.00021666444352243323
     x3771 c_u_x5580_ 1
     x3772 x4687 4.3332888704486633e-05
     x3772 c_u_x5580_ 1
     x3773 x4687 8.666577740897325e-06
     x3773 c_u_x5580_ 1
     x3774 x4687 1.7333155481794647e-06
     x3774 c_u_x5580_ 1
     x3775 x4687 3.4666310963589284e-07
     x3775 c_u_x5580_ 1
     x3776 x4687 0.00054166110880608321
     x3776 c_u_x5581_ 1
     x3777 x4687 0.00010833222176121661
     x3777 c_u_x5581_ 1
     x3778 x4687 2.1666444352243317e-05
     x3778 c_u_x5581_ 1
     x3779 x4687 4.3332888704486625e-06
     x3779 c_u_x5581_ 1
     x3780 x4687 8.6665777408973237e-07
     x3780 c_u_x5581_ 1
     x3781 x4687 1.7333155481794642e-07
     x3781 c_u_x5581_ 1
     x3782 x4687 3.466631096358928e-08
     x3782 c_u_x5581_ 1
     x3783 x4687 0.00054166110880608321
     x3783 c_u_x5582_ 1
     x3783 c_u_x5583_ 1
     x3784 x4687 0.00010833222176121661
     x3784 c_u_x5583_ 1
     x3785 x4687 2.1666444352243317e-05
     x3785 c_u_x5583_ 1
     x3786 x4687 4.3332888704486625e-06
     x3786 c_u_x5583_ 1
     x3787 x4687 8.6665777408973237e-07
     x3787 c_u_x5583_ 1
     x3788 x4687 1.7333155481794642e-07
     x3788 c_u_x5583_ 1
     x3789 x4687 3.466631096358928e-08
     x3789 c_u_x5583_ 1
     x3790 x4687 0.00021666444352243326
     x3790 c_u_x5584_ 1
     x3790 c_u_x5585_ 1
     x3791 x4687 4.333288870448664e-05
     x3791 c_u_x5585_ 1
     x3792 x4687 8.6665777408973267e-06
     x3792 c_u_x5585_ 1
     x3793 x4687 1.733315548179465e-06
     x3793 c_u_x5585_ 1
     x3794 x4687 3.466631096358929e-07
     x3794 c_u_x5585_ 1
     x3795 x4687 6.9332621927178561e-08
     x3795 c_u_x5585_ 1
     x3796 x4687 1.386652438543571e-08
     x3796 c_u_x5585_ 1
     x3797 x4687 2.7733048770871415e-09
     x3797 c_u_x5585_ 1
     x3798 x4687 0.00032499666528364992
     x3798 c_u_x5586_ 1
     x3798 c_u_x5587_ 1
     x3799 x4687 6.4999333056729974e-05
     x3799 c_u_x5587_ 1
     x3800 x4687 1.299986661134599e-05
     x3800 c_u_x5587_ 1
     x3801 x4687 2.5999733222691978e-06
     x3801 c_u_x5587_ 1
     x3802 x4687 5.1999466445383942e-07
     x3802 c_u_x5587_ 1
     x3803 x4687 1.0399893289076786e-07
     x3803 c_u_x5587_ 1
     x3804 x4687 2.0799786578153567e-08
     x3804 c_u_x5587_ 1
     x3805 x4687 0.0010833222176121664
     x3805 c_u_x5588_ 1
     x3805 c_u_x5589_ 1
     x3806 x4687 0.00021666444352243323
     x3806 c_u_x5589_ 1
     x3807 x4687 0.00054166110880608321
     x3807 c_u_x5590_ 1
     x3807 c_u_x5591_ 1
     x3808 x4687 0.00010833222176121661
     x3808 c_u_x5591_ 1
     x3809 x4687 2.1666444352243317e-05
     x3809 c_u_x5591_ 1
     x3810 x4687 4.3332888704486625e-06
     x3810 c_u_x5591_ 1
     x3811 x4687 8.6665777408973237e-07
     x3811 c_u_x5591_ 1
     x3812 x4687 1.7333155481794642e-07
     x3812 c_u_x5591_ 1
     x3813 x4687 0.00010833222176121664
     x3813 c_u_x5592_ 1
     x3813 c_u_x5593_ 1
     x3814 x4687 2.1666444352243323e-05
     x3814 c_u_x5593_ 1
     x3815 x4687 4.3332888704486633e-06
     x3815 c_u_x5593_ 1
     x3816 x4687 8.6665777408973258e-07
     x3816 c_u_x5593_ 1
     x3817 x4687 1.7333155481794647e-07
     x3817 c_u_x5593_ 1
     x3818 x4687 3.4666310963589287e-08
     x3818 c_u_x5593_ 1
     x3819 x4687 2.1666444352243323e-05
     x3819 c_u_x5594_ 1
     x3820 x4687 4.3332888704486633e-06
     x3820 c_u_x5594_ 1
     x3821 x4687 8.6665777408973248e-07
     x3821 c_u_x5594_ 1
     x3822 x4687 1.7333155481794647e-07
     x3822 c_u_x5594_ 1
     x3823 x4687 3.4666310963589287e-08
     x3823 c_u_x5594_ 1
     x3824 x4687 6.9332621927178559e-09
     x3824 c_u_x5594_ 1
     x3825 x4687 1.386652438543571e-09
     x3825 c_u_x5594_ 1
     x3826 x4687 2.1666444352243317e-05
     x3826 c_u_x5595_ 1
     x3827 x4687 4.3332888704486625e-06
     x3827 c_u_x5595_ 1
     x3828 x4687 8.6665777408973227e-07
     x3828 c_u_x5595_ 1
     x3829 x4687 0.00010833222176121663
     x3829 c_u_x5596_ 1
     x3829 c_u_x5597_ 1
     x3830 x4687 2.166644435224332e-05
     x3830 c_u_x5597_ 1
     x3831 x4687 4.3332888704486633e-06
     x3831 c_u_x5597_ 1
     x3832 x4687 8.6665777408973248e-07
     x3832 c_u_x5597_ 1
     x3833 x4687 1.7333155481794645e-07
     x3833 c_u_x5597_ 1
     x3834 x4687 3.466631096358928e-08
     x3834 c_u_x5597_ 1
     x3835 x4687 0.00054166110880608321
     x3835 c_u_x5598_ 1
     x3836 x4687 0.00010833222176121661
     x3836 c_u_x5598_ 1
     x3837 x4687 0.00075832555232851649
     x3837 c_u_x5599_ 1
     x3838 x4687 0.00015166511046570325
     x3838 c_u_x5599_ 1
     x3839 x4687 3.0333022093140643e-05
     x3839 c_u_x5599_ 1
     x3840 x4687 6.0666044186281277e-06
     x3840 c_u_x5599_ 1
     x3841 x4687 1.2133208837256253e-06
     x3841 c_u_x5599_ 1
     x3842 x4687 2.4266417674512502e-07
     x3842 c_u_x5599_ 1
     x3843 x4687 4.8532835349024994e-08
     x3843 c_u_x5599_ 1
     x3844 x4687 0.0010833222176121664
     x3844 c_u_x5600_ 1
     x3845 x4687 0.00021666444352243323
     x3845 c_u_x5600_ 1
     x3846 x4687 4.3332888704486633e-05
     x3846 c_u_x5600_ 1
     x3847 x4687 8.666577740897325e-06
     x3847 c_u_x5600_ 1
     x3848 x4687 1.7333155481794647e-06
     x3848 c_u_x5600_ 1
     x3849 x4687 3.4666310963589284e-07
     x3849 c_u_x5600_ 1
     x3850 x4687 6.9332621927178561e-08
     x3850 c_u_x5600_ 1
     x3851 x4687 1.3866524385435708e-08
     x3851 c_u_x5600_ 1
     x3852 x4687 2.7733048770871411e-09
     x3852 c_u_x5600_ 1
     x3853 x4687 5.5466097541742814e-10
     x3853 c_u_x5600_ 1
     x3854 x4687 0.00012999866611345995
     x3854 c_u_x5601_ 1
     x3854 c_u_x5602_ 1
     x3855 x4687 2.5999733222691983e-05
     x3855 c_u_x5602_ 1
     x3856 x4687 5.1999466445383955e-06
     x3856 c_u_x5602_ 1
     x3857 x4687 1.0399893289076788e-06
     x3857 c_u_x5602_ 1
     x3858 x4687 2.0799786578153572e-07
     x3858 c_u_x5602_ 1
     x3859 x4687 4.159957315630714e-08
     x3859 c_u_x5602_ 1
     x3860 x4687 0.0010833222176121664
     x3860 c_u_x5603_ 1
     x3861 x4687 0.00021666444352243323
     x3861 c_u_x5603_ 1
     x3862 x4687 4.3332888704486633e-05
     x3862 c_u_x5603_ 1
     x3863 x4687 8.666577740897325e-06
     x3863 c_u_x5603_ 1
     x3864 x4687 1.7333155481794647e-06
     x3864 c_u_x5603_ 1
     x3865 x4687 3.4666310963589284e-07
     x3865 c_u_x5603_ 1
     x3866 x4687 6.9332621927178561e-08
     x3866 c_u_x5603_ 1
     x3867 x4687 1.3866524385435708e-08
     x3867 c_u_x5603_ 1
     x3868 x4687 2.7733048770871411e-09
     x3868 c_u_x5603_ 1
     x3869 x4687 0.00054166110880608321
     x3869 c_u_x5604_ 1
     x3869 c_u_x5605_ 1
     x3870 x4687 0.00010833222176121661
     x3870 c_u_x5605_ 1
     x3871 x4687 2.1666444352243317e-05
     x3871 c_u_x5605_ 1
     x3872 x4687 4.3332888704486625e-06
     x3872 c_u_x5605_ 1
     x3873 x4687 8.6665777408973237e-07
     x3873 c_u_x5605_ 1
     x3874 x4687 1.7333155481794642e-07
     x3874 c_u_x5605_ 1
     x3875 x4687 3.466631096358928e-08
     x3875 c_u_x5605_ 1
     x3876 x4687 0.00054166110880608321
     x3876 c_u_x5606_ 1
     x3876 c_u_x5607_ 1
     x3877 x4687 0.00010833222176121661
     x3877 c_u_x5607_ 1
     x3878 x4687 2.1666444352243317e-05
     x3878 c_u_x5607_ 1
     x3879 x4687 4.3332888704486625e-06
     x3879 c_u_x5607_ 1
     x3880 x4687 0.00054166110880608321
     x3880 c_u_x5608_ 1
     x3881 x4687 0.00010833222176121661
     x3881 c_u_x5608_ 1
     x3882 x4687 2.1666444352243317e-05
     x3882 c_u_x5608_ 1
     x3883 x4687 4.3332888704486625e-06
     x3883 c_u_x5608_ 1
     x3884 x4687 8.6665777408973237e-07
     x3884 c_u_x5608_ 1
     x3885 x4687 1.7333155481794642e-07
     x3885 c_u_x5608_ 1
     x3886 x4687 3.466631096358928e-08
     x3886 c_u_x5608_ 1
     x3887 x4687 6.9332621927178542e-09
     x3887 c_u_x5608_ 1
     x3888 x4687 1.3866524385435706e-09
     x3888 c_u_x5608_ 1
     x3889 x4687 0.00021666444352243326
     x3889 c_u_x5609_ 1
     x3889 c_u_x5610_ 1
     x3890 x4687 4.333288870448664e-05
     x3890 c_u_x5610_ 1
     x3891 x4687 8.6665777408973267e-06
     x3891 c_u_x5610_ 1
     x3892 x4687 1.733315548179465e-06
     x3892 c_u_x5610_ 1
     x3893 x4687 3.466631096358929e-07
     x3893 c_u_x5610_ 1
     x3894 x4687 6.9332621927178561e-08
     x3894 c_u_x5610_ 1
     x3895 x4687 0.0016249833264182498
     x3895 c_u_x5611_ 1
     x3895 c_u_x5612_ 1
     x3896 x4687 0.00032499666528364987
     x3896 c_u_x5612_ 1
     x3897 x4687 6.499933305672996e-05
     x3897 c_u_x5612_ 1
     x3898 x4687 1.299986661134599e-05
     x3898 c_u_x5612_ 1
     x3899 x4687 2.5999733222691973e-06
     x3899 c_u_x5612_ 1
     x3900 x4687 0.00021666444352243326
     x3900 c_u_x5613_ 1
     x3901 x4687 4.333288870448664e-05
     x3901 c_u_x5613_ 1
     x3902 x4687 8.6665777408973267e-06
     x3902 c_u_x5613_ 1
     x3903 x4687 1.733315548179465e-06
     x3903 c_u_x5613_ 1
     x3904 x4687 0.00032499666528364987
     x3904 c_u_x5614_ 1
     x3904 c_u_x5615_ 1
     x3905 x4687 6.499933305672996e-05
     x3905 c_u_x5615_ 1
     x3906 x4687 0.0010833222176121664
     x3906 c_u_x5616_ 1
     x3906 c_u_x5617_ 1
     x3907 x4687 0.00021666444352243323
     x3907 c_u_x5617_ 1
     x3908 x4687 4.3332888704486633e-05
     x3908 c_u_x5617_ 1
     x3909 x4687 8.666577740897325e-06
     x3909 c_u_x5617_ 1
     x3910 x4687 1.7333155481794647e-06
     x3910 c_u_x5617_ 1
     x3911 x4687 3.4666310963589284e-07
     x3911 c_u_x5617_ 1
     x3912 x4687 6.9332621927178561e-08
     x3912 c_u_x5617_ 1
     x3913 x4687 1.3866524385435708e-08
     x3913 c_u_x5617_ 1
     x3914 x4687 0.00054166110880608321
     x3914 c_u_x5618_ 1
     x3914 c_u_x5619_ 1
     x3915 x4687 0.00010833222176121661
     x3915 c_u_x5619_ 1
     x3916 x4687 0.00021666444352243328
     x3916 c_u_x5620_ 1
     x3917 x4687 4.3332888704486647e-05
     x3917 c_u_x5620_ 1
     x3918 x4687 8.6665777408973267e-06
     x3918 c_u_x5620_ 1
     x3919 x4687 1.7333155481794652e-06
     x3919 c_u_x5620_ 1
     x3920 x4687 3.4666310963589295e-07
     x3920 c_u_x5620_ 1
     x3921 x4687 6.9332621927178574e-08
     x3921 c_u_x5620_ 1
     x3922 x4687 1.3866524385435712e-08
     x3922 c_u_x5620_ 1
     x3923 x4687 0.00054166110880608321
     x3923 c_u_x5621_ 1
     x3923 c_u_x5622_ 1
     x3924 x4687 0.00010833222176121661
     x3924 c_u_x5622_ 1
     x3925 x4687 2.1666444352243317e-05
     x3925 c_u_x5622_ 1
     x3926 x4687 4.3332888704486625e-06
     x3926 c_u_x5622_ 1
     x3927 x4687 8.6665777408973237e-07
     x3927 c_u_x5622_ 1
     x3928 x4687 1.7333155481794642e-07
     x3928 c_u_x5622_ 1
     x3929 x4687 3.466631096358928e-08
     x3929 c_u_x5622_ 1
     x3930 x4687 0.00054166110880608321
     x3930 c_u_x5623_ 1
     x3931 x4687 0.00010833222176121661
     x3931 c_u_x5623_ 1
     x3932 x4687 2.1666444352243317e-05
     x3932 c_u_x5623_ 1
     x3933 x4687 4.3332888704486625e-06
     x3933 c_u_x5623_ 1
     x3934 x4687 8.6665777408973237e-07
     x3934 c_u_x5623_ 1
     x3935 x4687 1.7333155481794642e-07
     x3935 c_u_x5623_ 1
     x3936 x4687 3.466631096358928e-08
     x3936 c_u_x5623_ 1
     x3937 x4687 0.00054166110880608321
     x3937 c_u_x5624_ 1
     x3937 c_u_x5625_ 1
     x3938 x4687 0.00010833222176121661
     x3938 c_u_x5625_ 1
     x3939 x4687 2.1666444352243317e-05
     x3939 c_u_x5625_ 1
     x3940 x4687 4.3332888704486625e-06
     x3940 c_u_x5625_ 1
     x3941 x4687 8.6665777408973237e-07
     x3941 c_u_x5625_ 1
     x3942 x4687 0.00054166110880608321
     x3942 c_u_x5626_ 1
     x3943 x4687 0.00010833222176121661
     x3943 c_u_x5626_ 1
     x3944 x4687 2.1666444352243317e-05
     x3944 c_u_x5626_ 1
     x3945 x4687 4.3332888704486625e-06
     x3945 c_u_x5626_ 1
     x3946 x4687 8.6665777408973237e-07
     x3946 c_u_x5626_ 1
     x3947 x4687 1.7333155481794642e-07
     x3947 c_u_x5626_ 1
     x3948 x4687 3.466631096358928e-08
     x3948 c_u_x5626_ 1
     x3949 x4687 6.9332621927178542e-09
     x3949 c_u_x5626_ 1
     x3950 x4687 1.3866524385435706e-09
     x3950 c_u_x5626_ 1
     x3951 x4687 0.00054166110880608321
     x3951 c_u_x5627_ 1
     x3951 c_u_x5628_ 1
     x3952 x4687 0.00010833222176121661
     x3952 c_u_x5628_ 1
     x3953 x4687 2.1666444352243317e-05
     x3953 c_u_x5628_ 1
     x3954 x4687 4.3332888704486625e-06
     x3954 c_u_x5628_ 1
     x3955 x4687 0.00010833222176121663
     x3955 c_u_x5629_ 1
     x3956 x4687 2.166644435224332e-05
     x3956 c_u_x5629_ 1
     x3957 x4687 4.3332888704486633e-06
     x3957 c_u_x5629_ 1
     x3958 x4687 8.6665777408973248e-07
     x3958 c_u_x5629_ 1
     x3959 x4687 1.7333155481794645e-07
     x3959 c_u_x5629_ 1
     x3960 x4687 0.00054166110880608321
     x3960 c_u_x5630_ 1
     x3960 c_u_x5631_ 1
     x3961 x4687 0.00010833222176121661
     x3961 c_u_x5631_ 1
     x3962 x4687 2.1666444352243317e-05
     x3962 c_u_x5631_ 1
     x3963 x4687 4.3332888704486625e-06
     x3963 c_u_x5631_ 1
     x3964 x4687 8.6665777408973237e-07
     x3964 c_u_x5631_ 1
     x3965 x4687 1.7333155481794642e-07
     x3965 c_u_x5631_ 1
     x3966 x4687 3.466631096358928e-08
     x3966 c_u_x5631_ 1
     x3967 x4687 0.00010833222176121663
     x3967 c_u_x5632_ 1
     x3968 x4687 2.166644435224332e-05
     x3968 c_u_x5632_ 1
     x3969 x4687 4.3332888704486633e-06
     x3969 c_u_x5632_ 1
     x3970 x4687 8.6665777408973248e-07
     x3970 c_u_x5632_ 1
     x3971 x4687 1.7333155481794645e-07
     x3971 c_u_x5632_ 1
     x3972 x4687 3.466631096358928e-08
     x3972 c_u_x5632_ 1
     x3973 x4687 6.9332621927178551e-09
     x3973 c_u_x5632_ 1
     x3974 x4687 1.3866524385435708e-09
     x3974 c_u_x5632_ 1
     x3975 x4687 0.0016249833264182498
     x3975 c_u_x5633_ 1
     x3976 x4687 0.00032499666528364987
     x3976 c_u_x5633_ 1
     x3977 x4687 6.499933305672996e-05
     x3977 c_u_x5633_ 1
     x3978 x4687 1.299986661134599e-05
     x3978 c_u_x5633_ 1
     x3979 x4687 2.5999733222691973e-06
     x3979 c_u_x5633_ 1
     x3980 x4687 5.1999466445383942e-07
     x3980 c_u_x5633_ 1
     x3981 x4687 1.0399893289076785e-07
     x3981 c_u_x5633_ 1
     x3982 x4687 2.0799786578153567e-08
     x3982 c_u_x5633_ 1
     x3983 x4687 4.1599573156307119e-09
     x3983 c_u_x5633_ 1
     x3984 x4687 0.0010833222176121664
     x3984 c_u_x5634_ 1
     x3984 c_u_x5635_ 1
     x3985 x4687 0.00021666444352243323
     x3985 c_u_x5635_ 1
     x3986 x4687 4.3332888704486633e-05
     x3986 c_u_x5635_ 1
     x3987 x4687 8.666577740897325e-06
     x3987 c_u_x5635_ 1
     x3988 x4687 1.7333155481794647e-06
     x3988 c_u_x5635_ 1
     x3989 x4687 3.4666310963589284e-07
     x3989 c_u_x5635_ 1
     x3990 x4687 0.0010833222176121664
     x3990 c_u_x5636_ 1
     x3990 c_u_x5637_ 1
     x3991 x4687 0.00021666444352243323
     x3991 c_u_x5637_ 1
     x3992 x4687 4.3332888704486633e-05
     x3992 c_u_x5637_ 1
     x3993 x4687 8.666577740897325e-06
     x3993 c_u_x5637_ 1
     x3994 x4687 1.7333155481794647e-06
     x3994 c_u_x5637_ 1
     x3995 x4687 0.00054166110880608321
     x3995 c_u_x5638_ 1
     x3995 c_u_x5639_ 1
     x3996 x4687 0.00010833222176121661
     x3996 c_u_x5639_ 1
     x3997 x4687 2.1666444352243317e-05
     x3997 c_u_x5639_ 1
     x3998 x4687 4.3332888704486625e-06
     x3998 c_u_x5639_ 1
     x3999 x4687 8.6665777408973237e-07
     x3999 c_u_x5639_ 1
     x4000 x4687 0.00054166110880608321
     x4000 c_u_x5640_ 1
     x4000 c_u_x5641_ 1
     x4001 x4687 0.00010833222176121661
     x4001 c_u_x5641_ 1
     x4002 x4687 2.1666444352243317e-05
     x4002 c_u_x5641_ 1
     x4003 x4687 4.3332888704486625e-06
     x4003 c_u_x5641_ 1
     x4004 x4687 8.6665777408973237e-07
     x4004 c_u_x5641_ 1
     x4005 x4687 1.7333155481794642e-07
     x4005 c_u_x5641_ 1
     x4006 x4687 0.00054166110880608321
     x4006 c_u_x5642_ 1
     x4006 c_u_x5643_ 1
     x4007 x4687 0.00010833222176121661
     x4007 c_u_x5643_ 1
     x4008 x4687 2.1666444352243317e-05
     x4008 c_u_x5643_ 1
     x4009 x4687 4.3332888704486625e-06
     x4009 c_u_x5643_ 1
     x4010 x4687 8.6665777408973237e-07
     x4010 c_u_x5643_ 1
     x4011 x4687 1.7333155481794642e-07
     x4011 c_u_x5643_ 1
     x4012 x4687 3.466631096358928e-08
     x4012 c_u_x5643_ 1
     x4013 x4687 0.00054166110880608321
     x4013 c_u_x5644_ 1
     x4013 c_u_x5645_ 1
     x4014 x4687 0.00010833222176121661
     x4014 c_u_x5645_ 1
     x4015 x4687 2.1666444352243317e-05
     x4015 c_u_x5645_ 1
     x4016 x4687 4.3332888704486625e-06
     x4016 c_u_x5645_ 1
     x4017 x4687 0.00054166110880608321
     x4017 c_u_x5646_ 1
     x4017 c_u_x5647_ 1
     x4018 x4687 0.00010833222176121661
     x4018 c_u_x5647_ 1
     x4019 x4687 2.1666444352243317e-05
     x4019 c_u_x5647_ 1
     x4020 x4687 4.3332888704486625e-06
     x4020 c_u_x5647_ 1
     x4021 x4687 8.6665777408973237e-07
     x4021 c_u_x5647_ 1
     x4022 x4687 0.00010833222176121664
     x4022 c_u_x5648_ 1
     x4023 x4687 2.1666444352243323e-05
     x4023 c_u_x5648_ 1
     x4024 x4687 4.3332888704486633e-06
     x4024 c_u_x5648_ 1
     x4025 x4687 8.6665777408973258e-07
     x4025 c_u_x5648_ 1
     x4026 x4687 1.7333155481794647e-07
     x4026 c_u_x5648_ 1
     x4027 x4687 3.4666310963589287e-08
     x4027 c_u_x5648_ 1
     x4028 x4687 6.9332621927178559e-09
     x4028 c_u_x5648_ 1
     x4029 x4687 1.386652438543571e-09
     x4029 c_u_x5648_ 1
     x4030 x4687 0.00010833222176121663
     x4030 c_u_x5649_ 1
     x4031 x4687 2.166644435224332e-05
     x4031 c_u_x5649_ 1
     x4032 x4687 4.3332888704486633e-06
     x4032 c_u_x5649_ 1
     x4033 x4687 8.6665777408973248e-07
     x4033 c_u_x5649_ 1
     x4034 x4687 1.7333155481794645e-07
     x4034 c_u_x5649_ 1
     x4035 x4687 3.466631096358928e-08
     x4035 c_u_x5649_ 1
     x4036 x4687 6.9332621927178551e-09
     x4036 c_u_x5649_ 1
     x4037 x4687 1.3866524385435708e-09
     x4037 c_u_x5649_ 1
     x4038 x4687 0.00010833222176121664
     x4038 c_u_x5650_ 1
     x4038 c_u_x5651_ 1
     x4039 x4687 2.1666444352243323e-05
     x4039 c_u_x5651_ 1
     x4040 x4687 4.3332888704486633e-06
     x4040 c_u_x5651_ 1
     x4041 x4687 8.6665777408973258e-07
     x4041 c_u_x5651_ 1
     x4042 x4687 1.7333155481794647e-07
     x4042 c_u_x5651_ 1
     x4043 x4687 3.4666310963589287e-08
     x4043 c_u_x5651_ 1
     x4044 x4687 0.00054166110880608321
     x4044 c_u_x5652_ 1
     x4045 x4687 0.00010833222176121661
     x4045 c_u_x5652_ 1
     x4046 x4687 2.1666444352243317e-05
     x4046 c_u_x5652_ 1
     x4047 x4687 4.3332888704486625e-06
     x4047 c_u_x5652_ 1
     x4048 x4687 8.6665777408973237e-07
     x4048 c_u_x5652_ 1
     x4049 x4687 1.7333155481794642e-07
     x4049 c_u_x5652_ 1
     x4050 x4687 0.00054166110880608321
     x4050 c_u_x5653_ 1
     x4050 c_u_x5654_ 1
     x4051 x4687 0.00010833222176121661
     x4051 c_u_x5654_ 1
     x4052 x4687 0.00032499666528364987
     x4052 c_u_x5655_ 1
     x4052 c_u_x5656_ 1
     x4053 x4687 6.499933305672996e-05
     x4053 c_u_x5656_ 1
     x4054 x4687 1.2999866611345988e-05
     x4054 c_u_x5656_ 1
     x4055 x4687 2.5999733222691973e-06
     x4055 c_u_x5656_ 1
     x4056 x4687 5.1999466445383932e-07
     x4056 c_u_x5656_ 1
     x4057 x4687 1.0399893289076785e-07
     x4057 c_u_x5656_ 1
     x4058 x4687 2.0799786578153564e-08
     x4058 c_u_x5656_ 1
     x4059 x4687 0.00010833222176121663
     x4059 c_u_x5657_ 1
     x4060 x4687 2.166644435224332e-05
     x4060 c_u_x5657_ 1
     x4061 x4687 4.3332888704486633e-06
     x4061 c_u_x5657_ 1
     x4062 x4687 8.6665777408973248e-07
     x4062 c_u_x5657_ 1
     x4063 x4687 0.00054166110880608321
     x4063 c_u_x5658_ 1
     x4063 c_u_x5659_ 1
     x4064 x4687 0.00010833222176121661
     x4064 c_u_x5659_ 1
     x4065 x4687 2.1666444352243317e-05
     x4065 c_u_x5659_ 1
     x4066 x4687 4.3332888704486625e-06
     x4066 c_u_x5659_ 1
     x4067 x4687 8.6665777408973237e-07
     x4067 c_u_x5659_ 1
     x4068 x4687 1.7333155481794642e-07
     x4068 c_u_x5659_ 1
     x4069 x4687 3.466631096358928e-08
     x4069 c_u_x5659_ 1
     x4070 x4687 0.00054166110880608321
     x4070 c_u_x5660_ 1
     x4071 x4687 0.00010833222176121661
     x4071 c_u_x5660_ 1
     x4072 x4687 2.1666444352243317e-05
     x4072 c_u_x5660_ 1
     x4073 x4687 4.3332888704486625e-06
     x4073 c_u_x5660_ 1
     x4074 x4687 8.6665777408973237e-07
     x4074 c_u_x5660_ 1
     x4075 x4687 1.7333155481794642e-07
     x4075 c_u_x5660_ 1
     x4076 x4687 3.466631096358928e-08
     x4076 c_u_x5660_ 1
     x4077 x4687 6.9332621927178542e-09
     x4077 c_u_x5660_ 1
     x4078 x4687 1.3866524385435706e-09
     x4078 c_u_x5660_ 1
     x4079 x4687 0.0016249833264182498
     x4079 c_u_x5661_ 1
     x4079 c_u_x5662_ 1
     x4080 x4687 0.00032499666528364987
     x4080 c_u_x5662_ 1
     x4081 x4687 6.499933305672996e-05
     x4081 c_u_x5662_ 1
     x4082 x4687 1.299986661134599e-05
     x4082 c_u_x5662_ 1
     x4083 x4687 2.5999733222691973e-06
     x4083 c_u_x5662_ 1
     x4084 x4687 5.1999466445383942e-07
     x4084 c_u_x5662_ 1
     x4085 x4687 0.00010833222176121663
     x4085 c_u_x5663_ 1
     x4086 x4687 2.166644435224332e-05
     x4086 c_u_x5663_ 1
     x4087 x4687 4.3332888704486633e-06
     x4087 c_u_x5663_ 1
     x4088 x4687 8.6665777408973248e-07
     x4088 c_u_x5663_ 1
     x4089 x4687 0.0010833222176121664
     x4089 c_u_x5664_ 1
     x4089 c_u_x5665_ 1
     x4090 x4687 0.00021666444352243323
     x4090 c_u_x5665_ 1
     x4091 x4687 4.3332888704486633e-05
     x4091 c_u_x5665_ 1
     x4092 x4687 8.666577740897325e-06
     x4092 c_u_x5665_ 1
     x4093 x4687 1.7333155481794647e-06
     x4093 c_u_x5665_ 1
     x4094 x4687 3.4666310963589284e-07
     x4094 c_u_x5665_ 1
     x4095 x4687 0.0002166644435224332
     x4095 c_u_x5666_ 1
     x4096 x4687 4.3332888704486633e-05
     x4096 c_u_x5666_ 1
     x4097 x4687 8.6665777408973233e-06
     x4097 c_u_x5666_ 1
     x4098 x4687 0.00054166110880608321
     x4098 c_u_x5667_ 1
     x4099 x4687 0.00010833222176121661
     x4099 c_u_x5667_ 1
     x4100 x4687 2.1666444352243317e-05
     x4100 c_u_x5667_ 1
     x4101 x4687 4.3332888704486625e-06
     x4101 c_u_x5667_ 1
     x4102 x4687 8.6665777408973237e-07
     x4102 c_u_x5667_ 1
     x4103 x4687 1.7333155481794642e-07
     x4103 c_u_x5667_ 1
     x4104 x4687 3.466631096358928e-08
     x4104 c_u_x5667_ 1
     x4105 x4687 0.00064999333056729985
     x4105 c_u_x5668_ 1
     x4106 x4687 0.00012999866611345995
     x4106 c_u_x5668_ 1
     x4107 x4687 2.599973322269198e-05
     x4107 c_u_x5668_ 1
     x4108 x4687 5.1999466445383955e-06
     x4108 c_u_x5668_ 1
     x4109 x4687 1.0399893289076788e-06
     x4109 c_u_x5668_ 1
     x4110 x4687 2.0799786578153572e-07
     x4110 c_u_x5668_ 1
     x4111 x4687 4.1599573156307134e-08
     x4111 c_u_x5668_ 1
     x4112 x4687 0.00054166110880608321
     x4112 c_u_x5669_ 1
     x4112 c_u_x5670_ 1
     x4113 x4687 0.00010833222176121661
     x4113 c_u_x5670_ 1
     x4114 x4687 2.1666444352243317e-05
     x4114 c_u_x5670_ 1
     x4115 x4687 4.3332888704486625e-06
     x4115 c_u_x5670_ 1
     x4116 x4687 0.00054166110880608321
     x4116 c_u_x5671_ 1
     x4116 c_u_x5672_ 1
     x4117 x4687 0.00010833222176121661
     x4117 c_u_x5672_ 1
     x4118 x4687 2.1666444352243317e-05
     x4118 c_u_x5672_ 1
     x4119 x4687 4.3332888704486625e-06
     x4119 c_u_x5672_ 1
     x4120 x4687 8.6665777408973237e-07
     x4120 c_u_x5672_ 1
     x4121 x4687 1.7333155481794642e-07
     x4121 c_u_x5672_ 1
     x4122 x4687 3.466631096358928e-08
     x4122 c_u_x5672_ 1
     x4123 x4687 6.9332621927178542e-09
     x4123 c_u_x5672_ 1
     x4124 x4687 0.00054166110880608321
     x4124 c_u_x5673_ 1
     x4124 c_u_x5674_ 1
     x4125 x4687 0.00010833222176121661
     x4125 c_u_x5674_ 1
     x4126 x4687 2.1666444352243317e-05
     x4126 c_u_x5674_ 1
     x4127 x4687 4.3332888704486625e-06
     x4127 c_u_x5674_ 1
     x4128 x4687 8.6665777408973237e-07
     x4128 c_u_x5674_ 1
     x4129 x4687 0.0010833222176121664
     x4129 c_u_x5675_ 1
     x4129 c_u_x5676_ 1
     x4130 x4687 0.00021666444352243323
     x4130 c_u_x5676_ 1
     x4131 x4687 4.3332888704486633e-05
     x4131 c_u_x5676_ 1
     x4132 x4687 8.666577740897325e-06
     x4132 c_u_x5676_ 1
     x4133 x4687 1.7333155481794647e-06
     x4133 c_u_x5676_ 1
     x4134 x4687 0.00054166110880608321
     x4134 c_u_x5677_ 1
     x4134 c_u_x5678_ 1
     x4135 x4687 0.00010833222176121661
     x4135 c_u_x5678_ 1
     x4136 x4687 2.1666444352243317e-05
     x4136 c_u_x5678_ 1
     x4137 x4687 4.3332888704486625e-06
     x4137 c_u_x5678_ 1
     x4138 x4687 8.6665777408973237e-07
     x4138 c_u_x5678_ 1
     x4139 x4687 1.7333155481794642e-07
     x4139 c_u_x5678_ 1
     x4140 x4687 3.466631096358928e-08
     x4140 c_u_x5678_ 1
     x4141 x4687 6.9332621927178542e-09
     x4141 c_u_x5678_ 1
     x4142 x4687 1.3866524385435706e-09
     x4142 c_u_x5678_ 1
     x4143 x4687 0.00010833222176121663
     x4143 c_u_x5679_ 1
     x4143 c_u_x5680_ 1
     x4144 x4687 2.166644435224332e-05
     x4144 c_u_x5680_ 1
     x4145 x4687 4.3332888704486633e-06
     x4145 c_u_x5680_ 1
     x4146 x4687 8.6665777408973248e-07
     x4146 c_u_x5680_ 1
     x4147 x4687 0.00021666444352243326
     x4147 c_u_x5681_ 1
     x4147 c_u_x5682_ 1
     x4148 x4687 4.333288870448664e-05
     x4148 c_u_x5682_ 1
     x4149 x4687 8.6665777408973267e-06
     x4149 c_u_x5682_ 1
     x4150 x4687 1.733315548179465e-06
     x4150 c_u_x5682_ 1
     x4151 x4687 3.466631096358929e-07
     x4151 c_u_x5682_ 1
     x4152 x4687 6.9332621927178561e-08
     x4152 c_u_x5682_ 1
     x4153 x4687 0.00021666444352243326
     x4153 c_u_x5683_ 1
     x4153 c_u_x5684_ 1
     x4154 x4687 4.333288870448664e-05
     x4154 c_u_x5684_ 1
     x4155 x4687 8.6665777408973267e-06
     x4155 c_u_x5684_ 1
     x4156 x4687 1.733315548179465e-06
     x4156 c_u_x5684_ 1
     x4157 x4687 3.466631096358929e-07
     x4157 c_u_x5684_ 1
     x4158 x4687 6.9332621927178561e-08
     x4158 c_u_x5684_ 1
     x4159 x4687 1.386652438543571e-08
     x4159 c_u_x5684_ 1
     x4160 x4687 0.0016249833264182498
     x4160 c_u_x5685_ 1
     x4160 c_u_x5686_ 1
     x4161 x4687 0.00032499666528364987
     x4161 c_u_x5686_ 1
     x4162 x4687 6.499933305672996e-05
     x4162 c_u_x5686_ 1
     x4163 x4687 1.299986661134599e-05
     x4163 c_u_x5686_ 1
     x4164 x4687 2.5999733222691973e-06
     x4164 c_u_x5686_ 1
     x4165 x4687 5.1999466445383942e-07
     x4165 c_u_x5686_ 1
     x4166 x4687 1.0399893289076785e-07
     x4166 c_u_x5686_ 1
     x4167 x4687 0.00010833222176121663
     x4167 c_u_x5687_ 1
     x4167 c_u_x5688_ 1
     x4168 x4687 2.166644435224332e-05
     x4168 c_u_x5688_ 1
     x4169 x4687 4.3332888704486633e-06
     x4169 c_u_x5688_ 1
     x4170 x4687 8.6665777408973248e-07
     x4170 c_u_x5688_ 1
     x4171 x4687 1.7333155481794645e-07
     x4171 c_u_x5688_ 1
     x4172 x4687 3.466631096358928e-08
     x4172 c_u_x5688_ 1
     x4173 x4687 6.9332621927178551e-09
     x4173 c_u_x5688_ 1
     x4174 x4687 1.3866524385435708e-09
     x4174 c_u_x5688_ 1
     x4175 x4687 2.7733048770871407e-10
     x4175 c_u_x5688_ 1
     x4176 x4687 0.00010833222176121663
     x4176 c_u_x5689_ 1
     x4177 x4687 2.166644435224332e-05
     x4177 c_u_x5689_ 1
     x4178 x4687 4.3332888704486633e-06
     x4178 c_u_x5689_ 1
     x4179 x4687 8.6665777408973248e-07
     x4179 c_u_x5689_ 1
     x4180 x4687 1.7333155481794645e-07
     x4180 c_u_x5689_ 1
     x4181 x4687 3.466631096358928e-08
     x4181 c_u_x5689_ 1
     x4182 x4687 0.00054166110880608321
     x4182 c_u_x5690_ 1
     x4182 c_u_x5691_ 1
     x4183 x4687 0.00010833222176121661
     x4183 c_u_x5691_ 1
     x4184 x4687 2.1666444352243317e-05
     x4184 c_u_x5691_ 1
     x4185 x4687 4.3332888704486625e-06
     x4185 c_u_x5691_ 1
     x4186 x4687 8.6665777408973237e-07
     x4186 c_u_x5691_ 1
     x4187 x4687 0.00043332888704486656
     x4187 c_u_x5692_ 1
     x4187 c_u_x5693_ 1
     x4188 x4687 8.6665777408973294e-05
     x4188 c_u_x5693_ 1
     x4189 x4687 1.7333155481794653e-05
     x4189 c_u_x5693_ 1
     x4190 x4687 3.4666310963589303e-06
     x4190 c_u_x5693_ 1
     x4191 x4687 6.933262192717859e-07
     x4191 c_u_x5693_ 1
     x4192 x4687 1.3866524385435715e-07
     x4192 c_u_x5693_ 1
     x4193 x4687 0.00054166110880608321
     x4193 c_u_x5694_ 1
     x4193 c_u_x5695_ 1
     x4194 x4687 0.00010833222176121661
     x4194 c_u_x5695_ 1
     x4195 x4687 0.00010833222176121663
     x4195 c_u_x5696_ 1
     x4196 x4687 2.166644435224332e-05
     x4196 c_u_x5696_ 1
     x4197 x4687 4.3332888704486633e-06
     x4197 c_u_x5696_ 1
     x4198 x4687 0.00054166110880608321
     x4198 c_u_x5697_ 1
     x4198 c_u_x5698_ 1
     x4199 x4687 0.00010833222176121661
     x4199 c_u_x5698_ 1
     x4200 x4687 2.1666444352243317e-05
     x4200 c_u_x5698_ 1
     x4201 x4687 4.3332888704486625e-06
     x4201 c_u_x5698_ 1
     x4202 x4687 8.6665777408973237e-07
     x4202 c_u_x5698_ 1
     x4203 x4687 0.00054166110880608321
     x4203 c_u_x5699_ 1
     x4203 c_u_x5700_ 1
     x4204 x4687 0.00010833222176121661
     x4204 c_u_x5700_ 1
     x4205 x4687 2.1666444352243317e-05
     x4205 c_u_x5700_ 1
     x4206 x4687 0.0010833222176121664
     x4206 c_u_x5701_ 1
     x4207 x4687 0.00021666444352243323
     x4207 c_u_x5701_ 1
     x4208 x4687 4.3332888704486633e-05
     x4208 c_u_x5701_ 1
     x4209 x4687 8.666577740897325e-06
     x4209 c_u_x5701_ 1
     x4210 x4687 1.7333155481794647e-06
     x4210 c_u_x5701_ 1
     x4211 x4687 3.4666310963589284e-07
     x4211 c_u_x5701_ 1
     x4212 x4687 6.9332621927178561e-08
     x4212 c_u_x5701_ 1
     x4213 x4687 1.3866524385435708e-08
     x4213 c_u_x5701_ 1
     x4214 x4687 0.00010833222176121663
     x4214 c_u_x5702_ 1
     x4214 c_u_x5703_ 1
     x4215 x4687 2.166644435224332e-05
     x4215 c_u_x5703_ 1
     x4216 x4687 4.3332888704486633e-06
     x4216 c_u_x5703_ 1
     x4217 x4687 8.6665777408973248e-07
     x4217 c_u_x5703_ 1
     x4218 x4687 0.00054166110880608321
     x4218 c_u_x5704_ 1
     x4218 c_u_x5705_ 1
     x4219 x4687 0.00010833222176121661
     x4219 c_u_x5705_ 1
     x4220 x4687 2.1666444352243317e-05
     x4220 c_u_x5705_ 1
     x4221 x4687 4.3332888704486625e-06
     x4221 c_u_x5705_ 1
     x4222 x4687 8.6665777408973237e-07
     x4222 c_u_x5705_ 1
     x4223 x4687 0.0010833222176121664
     x4223 c_u_x5706_ 1
     x4223 c_u_x5707_ 1
     x4224 x4687 0.00021666444352243323
     x4224 c_u_x5707_ 1
     x4225 x4687 4.3332888704486633e-05
     x4225 c_u_x5707_ 1
     x4226 x4687 8.666577740897325e-06
     x4226 c_u_x5707_ 1
     x4227 x4687 1.7333155481794647e-06
     x4227 c_u_x5707_ 1
     x4228 x4687 0.00054166110880608321
     x4228 c_u_x5708_ 1
     x4228 c_u_x5709_ 1
     x4229 x4687 0.00010833222176121661
     x4229 c_u_x5709_ 1
     x4230 x4687 2.1666444352243317e-05
     x4230 c_u_x5709_ 1
     x4231 x4687 4.3332888704486625e-06
     x4231 c_u_x5709_ 1
     x4232 x4687 8.6665777408973237e-07
     x4232 c_u_x5709_ 1
     x4233 x4687 1.7333155481794642e-07
     x4233 c_u_x5709_ 1
     x4234 x4687 3.466631096358928e-08
     x4234 c_u_x5709_ 1
     x4235 x4687 0.0002166644435224332
     x4235 c_u_x5710_ 1
     x4236 x4687 4.3332888704486633e-05
     x4236 c_u_x5710_ 1
     x4237 x4687 8.6665777408973233e-06
     x4237 c_u_x5710_ 1
     x4238 x4687 1.7333155481794645e-06
     x4238 c_u_x5710_ 1
     x4239 x4687 0.00054166110880608321
     x4239 c_u_x5711_ 1
     x4239 c_u_x5712_ 1
     x4240 x4687 0.00010833222176121661
     x4240 c_u_x5712_ 1
     x4241 x4687 2.1666444352243317e-05
     x4241 c_u_x5712_ 1
     x4242 x4687 4.3332888704486625e-06
     x4242 c_u_x5712_ 1
     x4243 x4687 8.6665777408973237e-07
     x4243 c_u_x5712_ 1
     x4244 x4687 1.7333155481794642e-07
     x4244 c_u_x5712_ 1
     x4245 x4687 3.466631096358928e-08
     x4245 c_u_x5712_ 1
     x4246 x4687 6.9332621927178542e-09
     x4246 c_u_x5712_ 1
     x4247 x4687 1.3866524385435706e-09
     x4247 c_u_x5712_ 1
     x4248 x4687 0.00054166110880608321
     x4248 c_u_x5713_ 1
     x4248 c_u_x5714_ 1
     x4249 x4687 0.00010833222176121661
     x4249 c_u_x5714_ 1
     x4250 x4687 2.1666444352243317e-05
     x4250 c_u_x5714_ 1
     x4251 x4687 4.3332888704486625e-06
     x4251 c_u_x5714_ 1
     x4252 x4687 0.00054166110880608321
     x4252 c_u_x5715_ 1
     x4252 c_u_x5716_ 1
     x4253 x4687 0.00010833222176121661
     x4253 c_u_x5716_ 1
     x4254 x4687 2.1666444352243317e-05
     x4254 c_u_x5716_ 1
     x4255 x4687 4.3332888704486625e-06
     x4255 c_u_x5716_ 1
     x4256 x4687 0.0010833222176121664
     x4256 c_u_x5717_ 1
     x4257 x4687 0.00021666444352243323
     x4257 c_u_x5717_ 1
     x4258 x4687 4.3332888704486633e-05
     x4258 c_u_x5717_ 1
     x4259 x4687 8.666577740897325e-06
     x4259 c_u_x5717_ 1
     x4260 x4687 1.7333155481794647e-06
     x4260 c_u_x5717_ 1
     x4261 x4687 3.4666310963589284e-07
     x4261 c_u_x5717_ 1
     x4262 x4687 6.9332621927178561e-08
     x4262 c_u_x5717_ 1
     x4263 x4687 1.3866524385435708e-08
     x4263 c_u_x5717_ 1
     x4264 x4687 2.7733048770871411e-09
     x4264 c_u_x5717_ 1
     x4265 x4687 5.5466097541742814e-10
     x4265 c_u_x5717_ 1
     x4266 x4687 0.0010833222176121664
     x4266 c_u_x5718_ 1
     x4267 x4687 0.00021666444352243323
     x4267 c_u_x5718_ 1
     x4268 x4687 4.3332888704486633e-05
     x4268 c_u_x5718_ 1
     x4269 x4687 8.666577740897325e-06
     x4269 c_u_x5718_ 1
     x4270 x4687 1.7333155481794647e-06
     x4270 c_u_x5718_ 1
     x4271 x4687 3.4666310963589284e-07
     x4271 c_u_x5718_ 1
     x4272 x4687 6.9332621927178561e-08
     x4272 c_u_x5718_ 1
     x4273 x4687 0.00010833222176121664
     x4273 c_u_x5719_ 1
     x4274 x4687 2.1666444352243323e-05
     x4274 c_u_x5719_ 1
     x4275 x4687 4.3332888704486633e-06
     x4275 c_u_x5719_ 1
     x4276 x4687 8.6665777408973258e-07
     x4276 c_u_x5719_ 1
     x4277 x4687 1.7333155481794647e-07
     x4277 c_u_x5719_ 1
     x4278 x4687 3.4666310963589287e-08
     x4278 c_u_x5719_ 1
     x4279 x4687 6.9332621927178559e-09
     x4279 c_u_x5719_ 1
     x4280 x4687 0.00054166110880608321
     x4280 c_u_x5720_ 1
     x4280 c_u_x5721_ 1
     x4281 x4687 0.00010833222176121661
     x4281 c_u_x5721_ 1
     x4282 x4687 2.1666444352243317e-05
     x4282 c_u_x5721_ 1
     x4283 x4687 4.3332888704486625e-06
     x4283 c_u_x5721_ 1
     x4284 x4687 8.6665777408973237e-07
     x4284 c_u_x5721_ 1
     x4285 x4687 1.7333155481794642e-07
     x4285 c_u_x5721_ 1
     x4286 x4687 3.466631096358928e-08
     x4286 c_u_x5721_ 1
     x4287 x4687 6.9332621927178542e-09
     x4287 c_u_x5721_ 1
     x4288 x4687 1.3866524385435706e-09
     x4288 c_u_x5721_ 1
     x4289 x4687 0.00064999333056729985
     x4289 c_u_x5722_ 1
     x4289 c_u_x5723_ 1
     x4290 x4687 0.00012999866611345995
     x4290 c_u_x5723_ 1
     x4291 x4687 2.599973322269198e-05
     x4291 c_u_x5723_ 1
     x4292 x4687 5.1999466445383955e-06
     x4292 c_u_x5723_ 1
     x4293 x4687 1.0399893289076788e-06
     x4293 c_u_x5723_ 1
     x4294 x4687 0.00054166110880608321
     x4294 c_u_x5724_ 1
     x4294 c_u_x5725_ 1
     x4295 x4687 0.00010833222176121661
     x4295 c_u_x5725_ 1
     x4296 x4687 2.1666444352243317e-05
     x4296 c_u_x5725_ 1
     x4297 x4687 4.3332888704486625e-06
     x4297 c_u_x5725_ 1
     x4298 x4687 0.00010833222176121664
     x4298 c_u_x5726_ 1
     x4298 c_u_x5727_ 1
     x4299 x4687 2.1666444352243323e-05
     x4299 c_u_x5727_ 1
     x4300 x4687 4.3332888704486633e-06
     x4300 c_u_x5727_ 1
     x4301 x4687 8.6665777408973258e-07
     x4301 c_u_x5727_ 1
     x4302 x4687 1.7333155481794647e-07
     x4302 c_u_x5727_ 1
     x4303 x4687 3.4666310963589287e-08
     x4303 c_u_x5727_ 1
     x4304 x4687 6.9332621927178559e-09
     x4304 c_u_x5727_ 1
     x4305 x4687 0.00054166110880608321
     x4305 c_u_x5728_ 1
     x4305 c_u_x5729_ 1
     x4306 x4687 0.00010833222176121661
     x4306 c_u_x5729_ 1
     x4307 x4687 2.1666444352243317e-05
     x4307 c_u_x5729_ 1
     x4308 x4687 4.3332888704486625e-06
     x4308 c_u_x5729_ 1
     x4309 x4687 8.6665777408973237e-07
     x4309 c_u_x5729_ 1
     x4310 x4687 0.0010833222176121664
     x4310 c_u_x5730_ 1
     x4311 x4687 0.00021666444352243323
     x4311 c_u_x5730_ 1
     x4312 x4687 4.3332888704486633e-05
     x4312 c_u_x5730_ 1
     x4313 x4687 8.666577740897325e-06
     x4313 c_u_x5730_ 1
     x4314 x4687 1.7333155481794647e-06
     x4314 c_u_x5730_ 1
     x4315 x4687 3.4666310963589284e-07
     x4315 c_u_x5730_ 1
     x4316 x4687 6.9332621927178561e-08
     x4316 c_u_x5730_ 1
     x4317 x4687 1.3866524385435708e-08
     x4317 c_u_x5730_ 1
     x4318 x4687 2.7733048770871411e-09
     x4318 c_u_x5730_ 1
     x4319 x4687 0.00054166110880608321
     x4319 c_u_x5731_ 1
     x4320 x4687 0.00010833222176121661
     x4320 c_u_x5731_ 1
     x4321 x4687 2.1666444352243317e-05
     x4321 c_u_x5731_ 1
     x4322 x4687 4.3332888704486625e-06
     x4322 c_u_x5731_ 1
     x4323 x4687 8.6665777408973237e-07
     x4323 c_u_x5731_ 1
     x4324 x4687 1.7333155481794642e-07
     x4324 c_u_x5731_ 1
     x4325 x4687 3.466631096358928e-08
     x4325 c_u_x5731_ 1
     x4326 x4687 0.00054166110880608321
     x4326 c_u_x5732_ 1
     x4327 x4687 0.00010833222176121661
     x4327 c_u_x5732_ 1
     x4328 x4687 0.00054166110880608321
     x4328 c_u_x5733_ 1
     x4328 c_u_x5734_ 1
     x4329 x4687 0.00010833222176121661
     x4329 c_u_x5734_ 1
     x4330 x4687 2.1666444352243317e-05
     x4330 c_u_x5734_ 1
     x4331 x4687 4.3332888704486625e-06
     x4331 c_u_x5734_ 1
     x4332 x4687 8.6665777408973237e-07
     x4332 c_u_x5734_ 1
     x4333 x4687 1.7333155481794642e-07
     x4333 c_u_x5734_ 1
     x4334 x4687 0.00054166110880608321
     x4334 c_u_x5735_ 1
     x4334 c_u_x5736_ 1
     x4335 x4687 0.00010833222176121661
     x4335 c_u_x5736_ 1
     x4336 x4687 2.1666444352243317e-05
     x4336 c_u_x5736_ 1
     x4337 x4687 4.3332888704486625e-06
     x4337 c_u_x5736_ 1
     x4338 x4687 8.6665777408973237e-07
     x4338 c_u_x5736_ 1
     x4339 x4687 1.7333155481794642e-07
     x4339 c_u_x5736_ 1
     x4340 x4687 0.00054166110880608321
     x4340 c_u_x5737_ 1
     x4340 c_u_x5738_ 1
     x4341 x4687 0.00010833222176121661
     x4341 c_u_x5738_ 1
     x4342 x4687 2.1666444352243317e-05
     x4342 c_u_x5738_ 1
     x4343 x4687 4.3332888704486625e-06
     x4343 c_u_x5738_ 1
     x4344 x4687 0.00054166110880608321
     x4344 c_u_x5739_ 1
     x4345 x4687 0.00010833222176121661
     x4345 c_u_x5739_ 1
     x4346 x4687 2.1666444352243317e-05
     x4346 c_u_x5739_ 1
     x4347 x4687 4.3332888704486625e-06
     x4347 c_u_x5739_ 1
     x4348 x4687 8.6665777408973237e-07
     x4348 c_u_x5739_ 1
     x4349 x4687 1.7333155481794642e-07
     x4349 c_u_x5739_ 1
     x4350 x4687 3.466631096358928e-08
     x4350 c_u_x5739_ 1
     x4351 x4687 6.9332621927178542e-09
     x4351 c_u_x5739_ 1
     x4352 x4687 0.00054166110880608321
     x4352 c_u_x5740_ 1
     x4352 c_u_x5741_ 1
     x4353 x4687 0.00010833222176121661
     x4353 c_u_x5741_ 1
     x4354 x4687 2.1666444352243317e-05
     x4354 c_u_x5741_ 1
     x4355 x4687 0.00054166110880608321
     x4355 c_u_x5742_ 1
     x4355 c_u_x5743_ 1
     x4356 x4687 0.00010833222176121661
     x4356 c_u_x5743_ 1
     x4357 x4687 2.1666444352243317e-05
     x4357 c_u_x5743_ 1
     x4358 x4687 0.0016249833264182498
     x4358 c_u_x5744_ 1
     x4358 c_u_x5745_ 1
     x4359 x4687 0.00032499666528364987
     x4359 c_u_x5745_ 1
     x4360 x4687 6.499933305672996e-05
     x4360 c_u_x5745_ 1
     x4361 x4687 1.299986661134599e-05
     x4361 c_u_x5745_ 1
     x4362 x4687 0.00054166110880608321
     x4362 c_u_x5746_ 1
     x4362 c_u_x5747_ 1
     x4363 x4687 0.00010833222176121661
     x4363 c_u_x5747_ 1
     x4364 x4687 2.1666444352243317e-05
     x4364 c_u_x5747_ 1
     x4365 x4687 4.3332888704486625e-06
     x4365 c_u_x5747_ 1
     x4366 x4687 8.6665777408973237e-07
     x4366 c_u_x5747_ 1
     x4367 x4687 0.00054166110880608321
     x4367 c_u_x5748_ 1
     x4367 c_u_x5749_ 1
     x4368 x4687 0.00010833222176121661
     x4368 c_u_x5749_ 1
     x4369 x4687 2.1666444352243317e-05
     x4369 c_u_x5749_ 1
     x4370 x4687 4.3332888704486625e-06
     x4370 c_u_x5749_ 1
     x4371 x4687 0.00054166110880608321
     x4371 c_u_x5750_ 1
     x4371 c_u_x5751_ 1
     x4372 x4687 0.00010833222176121661
     x4372 c_u_x5751_ 1
     x4373 x4687 2.1666444352243317e-05
     x4373 c_u_x5751_ 1
     x4374 x4687 4.3332888704486625e-06
     x4374 c_u_x5751_ 1
     x4375 x4687 8.6665777408973237e-07
     x4375 c_u_x5751_ 1
     x4376 x4687 1.7333155481794642e-07
     x4376 c_u_x5751_ 1
     x4377 x4687 0.00054166110880608321
     x4377 c_u_x5752_ 1
     x4378 x4687 0.00010833222176121661
     x4378 c_u_x5752_ 1
     x4379 x4687 2.1666444352243317e-05
     x4379 c_u_x5752_ 1
     x4380 x4687 4.3332888704486625e-06
     x4380 c_u_x5752_ 1
     x4381 x4687 8.6665777408973237e-07
     x4381 c_u_x5752_ 1
     x4382 x4687 1.7333155481794642e-07
     x4382 c_u_x5752_ 1
     x4383 x4687 0.00010833222176121664
     x4383 c_u_x5753_ 1
     x4383 c_u_x5754_ 1
     x4384 x4687 2.1666444352243323e-05
     x4384 c_u_x5754_ 1
     x4385 x4687 4.3332888704486633e-06
     x4385 c_u_x5754_ 1
     x4386 x4687 8.6665777408973258e-07
     x4386 c_u_x5754_ 1
     x4387 x4687 1.7333155481794647e-07
     x4387 c_u_x5754_ 1
     x4388 x4687 3.4666310963589287e-08
     x4388 c_u_x5754_ 1
     x4389 x4687 6.9332621927178559e-09
     x4389 c_u_x5754_ 1
     x4390 x4687 0.0010833222176121664
     x4390 c_u_x5755_ 1
     x4390 c_u_x5756_ 1
     x4391 x4687 0.00021666444352243323
     x4391 c_u_x5756_ 1
     x4392 x4687 4.3332888704486633e-05
     x4392 c_u_x5756_ 1
     x4393 x4687 8.666577740897325e-06
     x4393 c_u_x5756_ 1
     x4394 x4687 1.7333155481794647e-06
     x4394 c_u_x5756_ 1
     x4395 x4687 0.00054166110880608321
     x4395 c_u_x5757_ 1
     x4395 c_u_x5758_ 1
     x4396 x4687 0.00010833222176121661
     x4396 c_u_x5758_ 1
     x4397 x4687 2.1666444352243317e-05
     x4397 c_u_x5758_ 1
     x4398 x4687 4.3332888704486625e-06
     x4398 c_u_x5758_ 1
     x4399 x4687 8.6665777408973237e-07
     x4399 c_u_x5758_ 1
     x4400 x4687 0.00054166110880608321
     x4400 c_u_x5759_ 1
     x4400 c_u_x5760_ 1
     x4401 x4687 0.00010833222176121661
     x4401 c_u_x5760_ 1
     x4402 x4687 2.1666444352243317e-05
     x4402 c_u_x5760_ 1
     x4403 x4687 4.3332888704486625e-06
     x4403 c_u_x5760_ 1
     x4404 x4687 8.6665777408973237e-07
     x4404 c_u_x5760_ 1
     x4405 x4687 1.7333155481794642e-07
     x4405 c_u_x5760_ 1
     x4406 x4687 3.466631096358928e-08
     x4406 c_u_x5760_ 1
     x4407 x4687 6.9332621927178542e-09
     x4407 c_u_x5760_ 1
     x4408 x4687 0.00054166110880608321
     x4408 c_u_x5761_ 1
     x4409 x4687 0.00010833222176121661
     x4409 c_u_x5761_ 1
     x4410 x4687 2.1666444352243317e-05
     x4410 c_u_x5761_ 1
     x4411 x4687 4.3332888704486625e-06
     x4411 c_u_x5761_ 1
     x4412 x4687 8.6665777408973237e-07
     x4412 c_u_x5761_ 1
     x4413 x4687 1.7333155481794642e-07
     x4413 c_u_x5761_ 1
     x4414 x4687 0.00054166110880608321
     x4414 c_u_x5762_ 1
     x4415 x4687 0.00010833222176121661
     x4415 c_u_x5762_ 1
     x4416 x4687 2.1666444352243317e-05
     x4416 c_u_x5762_ 1
     x4417 x4687 4.3332888704486625e-06
     x4417 c_u_x5762_ 1
     x4418 x4687 8.6665777408973237e-07
     x4418 c_u_x5762_ 1
     x4419 x4687 1.7333155481794642e-07
     x4419 c_u_x5762_ 1
     x4420 x4687 3.466631096358928e-08
     x4420 c_u_x5762_ 1
     x4421 x4687 6.9332621927178542e-09
     x4421 c_u_x5762_ 1
     x4422 x4687 0.00054166110880608321
     x4422 c_u_x5763_ 1
     x4422 c_u_x5764_ 1
     x4423 x4687 0.00010833222176121661
     x4423 c_u_x5764_ 1
     x4424 x4687 2.1666444352243317e-05
     x4424 c_u_x5764_ 1
     x4425 x4687 4.3332888704486625e-06
     x4425 c_u_x5764_ 1
     x4426 x4687 0.00054166110880608321
     x4426 c_u_x5765_ 1
     x4427 x4687 0.00010833222176121661
     x4427 c_u_x5765_ 1
     x4428 x4687 0.00054166110880608321
     x4428 c_u_x5766_ 1
     x4428 c_u_x5767_ 1
     x4429 x4687 0.00010833222176121661
     x4429 c_u_x5767_ 1
     x4430 x4687 2.1666444352243317e-05
     x4430 c_u_x5767_ 1
     x4431 x4687 4.3332888704486625e-06
     x4431 c_u_x5767_ 1
     x4432 x4687 8.6665777408973237e-07
     x4432 c_u_x5767_ 1
     x4433 x4687 1.7333155481794642e-07
     x4433 c_u_x5767_ 1
     x4434 x4687 0.00054166110880608321
     x4434 c_u_x5768_ 1
     x4434 c_u_x5769_ 1
     x4435 x4687 0.00010833222176121661
     x4435 c_u_x5769_ 1
     x4436 x4687 2.1666444352243317e-05
     x4436 c_u_x5769_ 1
     x4437 x4687 4.3332888704486625e-06
     x4437 c_u_x5769_ 1
     x4438 x4687 8.6665777408973237e-07
     x4438 c_u_x5769_ 1
     x4439 x4687 0.00054166110880608321
     x4439 c_u_x5770_ 1
     x4439 c_u_x5771_ 1
     x4440 x4687 0.00010833222176121661
     x4440 c_u_x5771_ 1
     x4441 x4687 2.1666444352243317e-05
     x4441 c_u_x5771_ 1
     x4442 x4687 4.3332888704486625e-06
     x4442 c_u_x5771_ 1
     x4443 x4687 8.6665777408973237e-07
     x4443 c_u_x5771_ 1
     x4444 x4687 1.7333155481794642e-07
     x4444 c_u_x5771_ 1
     x4445 x4687 0.00054166110880608321
     x4445 c_u_x5772_ 1
     x4445 c_u_x5773_ 1
     x4446 x4687 0.00010833222176121661
     x4446 c_u_x5773_ 1
     x4447 x4687 0.00054166110880608321
     x4447 c_u_x5774_ 1
     x4447 c_u_x5775_ 1
     x4448 x4687 0.00010833222176121661
     x4448 c_u_x5775_ 1
     x4449 x4687 2.1666444352243317e-05
     x4449 c_u_x5775_ 1
     x4450 x4687 4.3332888704486625e-06
     x4450 c_u_x5775_ 1
     x4451 x4687 8.6665777408973237e-07
     x4451 c_u_x5775_ 1
     x4452 x4687 0.00021666444352243326
     x4452 c_u_x5776_ 1
     x4453 x4687 4.333288870448664e-05
     x4453 c_u_x5776_ 1
     x4454 x4687 8.6665777408973267e-06
     x4454 c_u_x5776_ 1
     x4455 x4687 1.733315548179465e-06
     x4455 c_u_x5776_ 1
     x4456 x4687 3.466631096358929e-07
     x4456 c_u_x5776_ 1
     x4457 x4687 6.9332621927178561e-08
     x4457 c_u_x5776_ 1
     x4458 x4687 0.00054166110880608321
     x4458 c_u_x5777_ 1
     x4458 c_u_x5778_ 1
     x4459 x4687 0.00010833222176121661
     x4459 c_u_x5778_ 1
     x4460 x4687 2.1666444352243317e-05
     x4460 c_u_x5778_ 1
     x4461 x4687 4.3332888704486625e-06
     x4461 c_u_x5778_ 1
     x4462 x4687 8.6665777408973237e-07
     x4462 c_u_x5778_ 1
     x4463 x4687 0.00054166110880608321
     x4463 c_u_x5779_ 1
     x4463 c_u_x5780_ 1
     x4464 x4687 0.00010833222176121661
     x4464 c_u_x5780_ 1
     x4465 x4687 2.1666444352243317e-05
     x4465 c_u_x5780_ 1
     x4466 x4687 4.3332888704486625e-06
     x4466 c_u_x5780_ 1
     x4467 x4687 8.6665777408973237e-07
     x4467 c_u_x5780_ 1
     x4468 x4687 1.7333155481794642e-07
     x4468 c_u_x5780_ 1
     x4469 x4687 0.00054166110880608321
     x4469 c_u_x5781_ 1
     x4469 c_u_x5782_ 1
     x4470 x4687 0.00010833222176121661
     x4470 c_u_x5782_ 1
     x4471 x4687 2.1666444352243317e-05
     x4471 c_u_x5782_ 1
     x4472 x4687 4.3332888704486625e-06
     x4472 c_u_x5782_ 1
     x4473 x4687 8.6665777408973237e-07
     x4473 c_u_x5782_ 1
     x4474 x4687 1.7333155481794642e-07
     x4474 c_u_x5782_ 1
     x4475 x4687 3.466631096358928e-08
     x4475 c_u_x5782_ 1
     x4476 x4687 0.00010833222176121663
     x4476 c_u_x5783_ 1
     x4477 x4687 2.166644435224332e-05
     x4477 c_u_x5783_ 1
     x4478 x4687 4.3332888704486633e-06
     x4478 c_u_x5783_ 1
     x4479 x4687 8.6665777408973248e-07
     x4479 c_u_x5783_ 1
     x4480 x4687 1.7333155481794645e-07
     x4480 c_u_x5783_ 1
     x4481 x4687 3.466631096358928e-08
     x4481 c_u_x5783_ 1
     x4482 x4687 6.9332621927178551e-09
     x4482 c_u_x5783_ 1
     x4483 x4687 0.00010833222176121663
     x4483 c_u_x5784_ 1
     x4483 c_u_x5785_ 1
     x4484 x4687 2.166644435224332e-05
     x4484 c_u_x5785_ 1
     x4485 x4687 4.3332888704486633e-06
     x4485 c_u_x5785_ 1
     x4486 x4687 8.6665777408973248e-07
     x4486 c_u_x5785_ 1
     x4487 x4687 1.7333155481794645e-07
     x4487 c_u_x5785_ 1
     x4488 x4687 3.466631096358928e-08
     x4488 c_u_x5785_ 1
     x4489 x4687 6.9332621927178551e-09
     x4489 c_u_x5785_ 1
     x4490 x4687 0.00054166110880608321
     x4490 c_u_x5786_ 1
     x4490 c_u_x5787_ 1
     x4491 x4687 0.00010833222176121661
     x4491 c_u_x5787_ 1
     x4492 x4687 2.1666444352243317e-05
     x4492 c_u_x5787_ 1
     x4493 x4687 4.3332888704486625e-06
     x4493 c_u_x5787_ 1
     x4494 x4687 8.6665777408973237e-07
     x4494 c_u_x5787_ 1
     x4495 x4687 0.00054166110880608321
     x4495 c_u_x5788_ 1
     x4496 x4687 0.00010833222176121661
     x4496 c_u_x5788_ 1
     x4497 x4687 2.1666444352243317e-05
     x4497 c_u_x5788_ 1
     x4498 x4687 4.3332888704486625e-06
     x4498 c_u_x5788_ 1
     x4499 x4687 8.6665777408973237e-07
     x4499 c_u_x5788_ 1
     x4500 x4687 1.7333155481794642e-07
     x4500 c_u_x5788_ 1
     x4501 x4687 3.466631096358928e-08
     x4501 c_u_x5788_ 1
     x4502 x4687 0.00054166110880608321
     x4502 c_u_x5789_ 1
     x4502 c_u_x5790_ 1
     x4503 x4687 0.00010833222176121661
     x4503 c_u_x5790_ 1
     x4504 x4687 2.1666444352243317e-05
     x4504 c_u_x5790_ 1
     x4505 x4687 4.3332888704486625e-06
     x4505 c_u_x5790_ 1
     x4506 x4687 8.6665777408973237e-07
     x4506 c_u_x5790_ 1
     x4507 x4687 1.7333155481794642e-07
     x4507 c_u_x5790_ 1
     x4508 x4687 3.466631096358928e-08
     x4508 c_u_x5790_ 1
     x4509 x4687 0.00010833222176121664
     x4509 c_u_x5791_ 1
     x4509 c_u_x5792_ 1
     x4510 x4687 2.1666444352243323e-05
     x4510 c_u_x5792_ 1
     x4511 x4687 4.3332888704486633e-06
     x4511 c_u_x5792_ 1
     x4512 x4687 8.6665777408973258e-07
     x4512 c_u_x5792_ 1
     x4513 x4687 1.7333155481794647e-07
     x4513 c_u_x5792_ 1
     x4514 x4687 3.4666310963589287e-08
     x4514 c_u_x5792_ 1
     x4515 x4687 6.9332621927178559e-09
     x4515 c_u_x5792_ 1
     x4516 x4687 1.386652438543571e-09
     x4516 c_u_x5792_ 1
     x4517 x4687 0.00054166110880608321
     x4517 c_u_x5793_ 1
     x4517 c_u_x5794_ 1
     x4518 x4687 0.00010833222176121661
     x4518 c_u_x5794_ 1
     x4519 x4687 2.1666444352243317e-05
     x4519 c_u_x5794_ 1
     x4520 x4687 4.3332888704486625e-06
     x4520 c_u_x5794_ 1
     x4521 x4687 8.6665777408973237e-07
     x4521 c_u_x5794_ 1
     x4522 x4687 1.7333155481794642e-07
     x4522 c_u_x5794_ 1
     x4523 x4687 3.466631096358928e-08
     x4523 c_u_x5794_ 1
     x4524 x4687 6.9332621927178542e-09
     x4524 c_u_x5794_ 1
     x4525 x4687 0.00054166110880608321
     x4525 c_u_x5795_ 1
     x4526 x4687 0.00010833222176121661
     x4526 c_u_x5795_ 1
     x4527 x4687 2.1666444352243317e-05
     x4527 c_u_x5795_ 1
     x4528 x4687 4.3332888704486625e-06
     x4528 c_u_x5795_ 1
     x4529 x4687 8.6665777408973237e-07
     x4529 c_u_x5795_ 1
     x4530 x4687 1.7333155481794642e-07
     x4530 c_u_x5795_ 1
     x4531 x4687 0.00054166110880608321
     x4531 c_u_x5796_ 1
     x4531 c_u_x5797_ 1
     x4532 x4687 0.00010833222176121661
     x4532 c_u_x5797_ 1
     x4533 x4687 2.1666444352243317e-05
     x4533 c_u_x5797_ 1
     x4534 x4687 0.00010833222176121663
     x4534 c_u_x5798_ 1
     x4535 x4687 2.166644435224332e-05
     x4535 c_u_x5798_ 1
     x4536 x4687 4.3332888704486633e-06
     x4536 c_u_x5798_ 1
     x4537 x4687 8.6665777408973248e-07
     x4537 c_u_x5798_ 1
     x4538 x4687 0.00010833222176121664
     x4538 c_u_x5799_ 1
     x4539 x4687 2.1666444352243323e-05
     x4539 c_u_x5799_ 1
     x4540 x4687 4.3332888704486633e-06
     x4540 c_u_x5799_ 1
     x4541 x4687 8.6665777408973258e-07
     x4541 c_u_x5799_ 1
     x4542 x4687 1.7333155481794647e-07
     x4542 c_u_x5799_ 1
     x4543 x4687 3.4666310963589287e-08
     x4543 c_u_x5799_ 1
     x4544 x4687 6.9332621927178559e-09
     x4544 c_u_x5799_ 1
     x4545 x4687 1.386652438543571e-09
     x4545 c_u_x5799_ 1
     x4546 x4687 2.166644435224332e-05
     x4546 c_u_x5800_ 1
     x4546 c_u_x5801_ 1
     x4547 x4687 4.3332888704486633e-06
     x4547 c_u_x5801_ 1
     x4548 x4687 8.6665777408973237e-07
     x4548 c_u_x5801_ 1
     x4549 x4687 1.7333155481794645e-07
     x4549 c_u_x5801_ 1
     x4550 x4687 3.466631096358928e-08
     x4550 c_u_x5801_ 1
     x4551 x4687 6.9332621927178551e-09
     x4551 c_u_x5801_ 1
     x4552 x4687 1.3866524385435706e-09
     x4552 c_u_x5801_ 1
     x4553 x4687 0.00010833222176121663
     x4553 c_u_x5802_ 1
     x4554 x4687 2.166644435224332e-05
     x4554 c_u_x5802_ 1
     x4555 x4687 4.3332888704486633e-06
     x4555 c_u_x5802_ 1
     x4556 x4687 8.6665777408973248e-07
     x4556 c_u_x5802_ 1
     x4557 x4687 1.7333155481794645e-07
     x4557 c_u_x5802_ 1
     x4558 x4687 3.466631096358928e-08
     x4558 c_u_x5802_ 1
     x4559 x4687 6.9332621927178551e-09
     x4559 c_u_x5802_ 1
     x4560 x4687 0.00054166110880608321
     x4560 c_u_x5803_ 1
     x4560 c_u_x5804_ 1
     x4561 x4687 0.00010833222176121661
     x4561 c_u_x5804_ 1
     x4562 x4687 2.1666444352243317e-05
     x4562 c_u_x5804_ 1
     x4563 x4687 4.3332888704486625e-06
     x4563 c_u_x5804_ 1
     x4564 x4687 0.00054166110880608321
     x4564 c_u_x5805_ 1
     x4564 c_u_x5806_ 1
     x4565 x4687 0.00010833222176121661
     x4565 c_u_x5806_ 1
     x4566 x4687 2.1666444352243317e-05
     x4566 c_u_x5806_ 1
     x4567 x4687 4.3332888704486625e-06
     x4567 c_u_x5806_ 1
     x4568 x4687 8.6665777408973237e-07
     x4568 c_u_x5806_ 1
     x4569 x4687 1.7333155481794642e-07
     x4569 c_u_x5806_ 1
     x4570 x4687 0.00054166110880608321
     x4570 c_u_x5807_ 1
     x4570 c_u_x5808_ 1
     x4571 x4687 0.00010833222176121661
     x4571 c_u_x5808_ 1
     x4572 x4687 2.1666444352243317e-05
     x4572 c_u_x5808_ 1
     x4573 x4687 4.3332888704486625e-06
     x4573 c_u_x5808_ 1
     x4574 x4687 8.6665777408973237e-07
     x4574 c_u_x5808_ 1
     x4575 x4687 1.7333155481794642e-07
     x4575 c_u_x5808_ 1
     x4576 x4687 3.466631096358928e-08
     x4576 c_u_x5808_ 1
     x4577 x4687 6.9332621927178542e-09
     x4577 c_u_x5808_ 1
     x4578 x4687 1.3866524385435706e-09
     x4578 c_u_x5808_ 1
     x4579 x4687 0.00010833222176121663
     x4579 c_u_x5809_ 1
     x4580 x4687 2.166644435224332e-05
     x4580 c_u_x5809_ 1
     x4581 x4687 4.3332888704486633e-06
     x4581 c_u_x5809_ 1
     x4582 x4687 8.6665777408973248e-07
     x4582 c_u_x5809_ 1
     x4583 x4687 1.7333155481794645e-07
     x4583 c_u_x5809_ 1
     x4584 x4687 0.00054166110880608321
     x4584 c_u_x5810_ 1
     x4584 c_u_x5811_ 1
     x4585 x4687 0.00010833222176121661
     x4585 c_u_x5811_ 1
     x4586 x4687 2.1666444352243317e-05
     x4586 c_u_x5811_ 1
     x4587 x4687 0.00054166110880608321
     x4587 c_u_x5812_ 1
     x4587 c_u_x5813_ 1
     x4588 x4687 0.00010833222176121661
     x4588 c_u_x5813_ 1
     x4589 x4687 2.1666444352243317e-05
     x4589 c_u_x5813_ 1
     x4590 x4687 0.00010833222176121663
     x4590 c_u_x5814_ 1
     x4591 x4687 2.166644435224332e-05
     x4591 c_u_x5814_ 1
     x4592 x4687 4.3332888704486633e-06
     x4592 c_u_x5814_ 1
     x4593 x4687 8.6665777408973248e-07
     x4593 c_u_x5814_ 1
     x4594 x4687 0.00054166110880608321
     x4594 c_u_x5815_ 1
     x4595 x4687 0.00010833222176121661
     x4595 c_u_x5815_ 1
     x4596 x4687 2.1666444352243317e-05
     x4596 c_u_x5815_ 1
     x4597 x4687 4.3332888704486625e-06
     x4597 c_u_x5815_ 1
     x4598 x4687 8.6665777408973237e-07
     x4598 c_u_x5815_ 1
     x4599 x4687 1.7333155481794642e-07
     x4599 c_u_x5815_ 1
     x4600 x4687 3.466631096358928e-08
     x4600 c_u_x5815_ 1
     x4601 x4687 0.00054166110880608321
     x4601 c_u_x5816_ 1
     x4601 c_u_x5817_ 1
     x4602 x4687 0.00010833222176121661
     x4602 c_u_x5817_ 1
     x4603 x4687 2.1666444352243317e-05
     x4603 c_u_x5817_ 1
     x4604 x4687 4.3332888704486625e-06
     x4604 c_u_x5817_ 1
     x4605 x4687 8.6665777408973237e-07
     x4605 c_u_x5817_ 1
     x4606 x4687 1.7333155481794642e-07
     x4606 c_u_x5817_ 1
     x4607 x4687 0.00010833222176121663
     x4607 c_u_x5818_ 1
     x4608 x4687 2.166644435224332e-05
     x4608 c_u_x5818_ 1
     x4609 x4687 4.3332888704486633e-06
     x4609 c_u_x5818_ 1
     x4610 x4687 8.6665777408973248e-07
     x4610 c_u_x5818_ 1
     x4611 x4687 0.00054166110880608321
     x4611 c_u_x5819_ 1
     x4612 x4687 0.00010833222176121661
     x4612 c_u_x5819_ 1
     x4613 x4687 2.1666444352243317e-05
     x4613 c_u_x5819_ 1
     x4614 x4687 4.3332888704486625e-06
     x4614 c_u_x5819_ 1
     x4615 x4687 8.6665777408973237e-07
     x4615 c_u_x5819_ 1
     x4616 x4687 1.7333155481794642e-07
     x4616 c_u_x5819_ 1
     x4617 x4687 3.466631096358928e-08
     x4617 c_u_x5819_ 1
     x4618 x4687 0.00054166110880608321
     x4618 c_u_x5820_ 1
     x4619 x4687 0.00010833222176121661
     x4619 c_u_x5820_ 1
     x4620 x4687 2.1666444352243317e-05
     x4620 c_u_x5820_ 1
     x4621 x4687 4.3332888704486625e-06
     x4621 c_u_x5820_ 1
     x4622 x4687 8.6665777408973237e-07
     x4622 c_u_x5820_ 1
     x4623 x4687 1.7333155481794642e-07
     x4623 c_u_x5820_ 1
     x4624 x4687 0.00054166110880608321
     x4624 c_u_x5821_ 1
     x4624 c_u_x5822_ 1
     x4625 x4687 0.00010833222176121661
     x4625 c_u_x5822_ 1
     x4626 x4687 2.1666444352243317e-05
     x4626 c_u_x5822_ 1
     x4627 x4687 0.00054166110880608321
     x4627 c_u_x5823_ 1
     x4627 c_u_x5824_ 1
     x4628 x4687 0.00010833222176121661
     x4628 c_u_x5824_ 1
     x4629 x4687 2.1666444352243317e-05
     x4629 c_u_x5824_ 1
     x4630 x4687 4.3332888704486625e-06
     x4630 c_u_x5824_ 1
     x4631 x4687 0.00054166110880608321
     x4631 c_u_x5825_ 1
     x4632 x4687 0.00010833222176121661
     x4632 c_u_x5825_ 1
     x4633 x4687 2.1666444352243317e-05
     x4633 c_u_x5825_ 1
     x4634 x4687 4.3332888704486625e-06
     x4634 c_u_x5825_ 1
     x4635 x4687 8.6665777408973237e-07
     x4635 c_u_x5825_ 1
     x4636 x4687 1.7333155481794642e-07
     x4636 c_u_x5825_ 1
     x4637 x4687 3.466631096358928e-08
     x4637 c_u_x5825_ 1
     x4638 x4687 6.9332621927178542e-09
     x4638 c_u_x5825_ 1
     x4639 x4687 0.00054166110880608321
     x4639 c_u_x5826_ 1
     x4639 c_u_x5827_ 1
     x4640 x4687 0.00010833222176121661
     x4640 c_u_x5827_ 1
     x4641 x4687 2.1666444352243317e-05
     x4641 c_u_x5827_ 1
     x4642 x4687 4.3332888704486625e-06
     x4642 c_u_x5827_ 1
     x4643 x4687 0.00010833222176121664
     x4643 c_u_x5828_ 1
     x4644 x4687 2.1666444352243323e-05
     x4644 c_u_x5828_ 1
     x4645 x4687 4.3332888704486633e-06
     x4645 c_u_x5828_ 1
     x4646 x4687 8.6665777408973258e-07
     x4646 c_u_x5828_ 1
     x4647 x4687 1.7333155481794647e-07
     x4647 c_u_x5828_ 1
     x4648 x4687 3.4666310963589287e-08
     x4648 c_u_x5828_ 1
     x4649 x4687 6.9332621927178559e-09
     x4649 c_u_x5828_ 1
     x4650 x4687 0.0001083322217612166
     x4650 c_u_x5829_ 1
     x4651 x4687 2.1666444352243317e-05
     x4651 c_u_x5829_ 1
     x4652 x4687 4.3332888704486616e-06
     x4652 c_u_x5829_ 1
     x4653 x4687 0.00054166110880608321
     x4653 c_u_x5830_ 1
     x4653 c_u_x5831_ 1
     x4654 x4687 0.00010833222176121661
     x4654 c_u_x5831_ 1
     x4655 x4687 2.1666444352243317e-05
     x4655 c_u_x5831_ 1
     x4656 x4687 4.3332888704486625e-06
     x4656 c_u_x5831_ 1
     x4657 x4687 8.6665777408973237e-07
     x4657 c_u_x5831_ 1
     x4658 x4687 1.7333155481794642e-07
     x4658 c_u_x5831_ 1
     x4659 x4687 0.0010833222176121664
     x4659 c_u_x5832_ 1
     x4659 c_u_x5833_ 1
     x4660 x4687 0.00021666444352243323
     x4660 c_u_x5833_ 1
     x4661 x4687 0.00054166110880608321
     x4661 c_u_x5834_ 1
     x4661 c_u_x5835_ 1
     x4662 x4687 0.00010833222176121661
     x4662 c_u_x5835_ 1
     x4663 x4687 2.1666444352243317e-05
     x4663 c_u_x5835_ 1
     x4664 x4687 4.3332888704486625e-06
     x4664 c_u_x5835_ 1
     x4665 x4687 8.6665777408973237e-07
     x4665 c_u_x5835_ 1
     x4666 x4687 0.00010833222176121664
     x4666 c_u_x5836_ 1
     x4667 x4687 2.1666444352243323e-05
     x4667 c_u_x5836_ 1
     x4668 x4687 4.3332888704486633e-06
     x4668 c_u_x5836_ 1
     x4669 x4687 8.6665777408973258e-07
     x4669 c_u_x5836_ 1
     x4670 x4687 1.7333155481794647e-07
     x4670 c_u_x5836_ 1
     x4671 x4687 3.4666310963589287e-08
     x4671 c_u_x5836_ 1
     x4672 x4687 6.9332621927178559e-09
     x4672 c_u_x5836_ 1
     x4673 x4687 1.386652438543571e-09
     x4673 c_u_x5836_ 1
     x4674 x4687 2.7733048770871412e-10
     x4674 c_u_x5836_ 1
     x4675 x4687 0.00054166110880608321
     x4675 c_u_x5837_ 1
     x4675 c_u_x5838_ 1
     x4676 x4687 0.00010833222176121661
     x4676 c_u_x5838_ 1
     x4677 x4687 0.00054166110880608321
     x4677 c_u_x5839_ 1
     x4677 c_u_x5840_ 1
     x4678 x4687 0.00010833222176121661
     x4678 c_u_x5840_ 1
     x4679 x4687 0.00054166110880608321
     x4679 c_u_x5841_ 1
     x4679 c_u_x5842_ 1
     x4680 x4687 0.00010833222176121661
     x4680 c_u_x5842_ 1
     x4681 x4687 2.1666444352243317e-05
     x4681 c_u_x5842_ 1
     x4682 x4687 0.00054166110880608321
     x4682 c_u_x5843_ 1
     x4682 c_u_x5844_ 1
     x4683 x4687 0.00010833222176121661
     x4683 c_u_x5844_ 1
     x4684 x4687 2.1666444352243317e-05
     x4684 c_u_x5844_ 1
     x4685 x4687 4.3332888704486625e-06
     x4685 c_u_x5844_ 1
     x4686 x4687 8.6665777408973237e-07
     x4686 c_u_x5844_ 1
RHS
     RHS c_e_x4688_ 1
     RHS c_e_x4689_ 0
     RHS c_e_x4690_ 0
     RHS c_e_x4691_ 0
     RHS c_e_x4692_ 0
     RHS c_e_x4693_ 0
     RHS c_u_x4694_ 0
     RHS c_e_x4695_ 0
     RHS c_u_x4696_ 0
     RHS c_e_x4697_ 0
     RHS c_u_x4698_ 0
     RHS c_e_x4699_ 0
     RHS c_u_x4700_ 0
     RHS c_e_x4701_ 0
     RHS c_u_x4702_ 0
     RHS c_e_x4703_ 0
     RHS c_u_x4704_ 0
     RHS c_e_x4705_ 0
     RHS c_u_x4706_ 0
     RHS c_e_x4707_ 0
     RHS c_u_x4708_ 0
     RHS c_e_x4709_ 0
     RHS c_u_x4710_ 0
     RHS c_e_x4711_ 0
     RHS c_u_x4712_ 0
     RHS c_e_x4713_ 0
     RHS c_u_x4714_ 0
     RHS c_e_x4715_ 0
     RHS c_u_x4716_ 0
     RHS c_e_x4717_ 0
     RHS c_u_x4718_ 0
     RHS c_e_x4719_ 0
     RHS c_u_x4720_ 0
     RHS c_e_x4721_ 0
     RHS c_u_x4722_ 0
     RHS c_e_x4723_ 0
     RHS c_u_x4724_ 0
     RHS c_e_x4725_ 0
     RHS c_u_x4726_ 0
     RHS c_e_x4727_ 0
     RHS c_u_x4728_ 0
     RHS c_e_x4729_ 0
     RHS c_u_x4730_ 0
     RHS c_e_x4731_ 0
     RHS c_u_x4732_ 0
     RHS c_e_x4733_ 0
     RHS c_u_x4734_ 0
     RHS c_e_x4735_ 0
     RHS c_u_x4736_ 0
     RHS c_e_x4737_ 0
     RHS c_u_x4738_ 0
     RHS c_e_x4739_ 0
     RHS c_u_x4740_ 0
     RHS c_e_x4741_ 0
     RHS c_u_x4742_ 0
     RHS c_e_x4743_ 0
     RHS c_u_x4744_ 0
     RHS c_e_x4745_ 0
     RHS c_u_x4746_ 0
     RHS c_e_x4747_ 0
     RHS c_u_x4748_ 0
     RHS c_e_x4749_ 0
     RHS c_u_x4750_ 0
     RHS c_e_x4751_ 0
     RHS c_u_x4752_ 0
     RHS c_e_x4753_ 0
     RHS c_u_x4754_ 0
     RHS c_e_x4755_ 0
     RHS c_u_x4756_ 0
     RHS c_e_x4757_ 0
     RHS c_u_x4758_ 0
     RHS c_e_x4759_ 0
     RHS c_u_x4760_ 0
     RHS c_e_x4761_ 0
     RHS c_u_x4762_ 0
     RHS c_e_x4763_ 0
     RHS c_u_x4764_ 0
     RHS c_e_x4765_ 0
     RHS c_u_x4766_ 0
     RHS c_e_x4767_ 0
     RHS c_u_x4768_ 0
     RHS c_e_x4769_ 0
     RHS c_u_x4770_ 0
     RHS c_e_x4771_ 0
     RHS c_u_x4772_ 0
     RHS c_e_x4773_ 0
     RHS c_u_x4774_ 0
     RHS c_e_x4775_ 0
     RHS c_u_x4776_ 0
     RHS c_e_x4777_ 0
     RHS c_u_x4778_ 0
     RHS c_e_x4779_ 0
     RHS c_u_x4780_ 0
     RHS c_e_x4781_ 0
     RHS c_u_x4782_ 0
     RHS c_e_x4783_ 0
     RHS c_u_x4784_ 0
     RHS c_e_x4785_ 0
     RHS c_u_x4786_ 0
     RHS c_e_x4787_ 0
     RHS c_u_x4788_ 0
     RHS c_e_x4789_ 0
     RHS c_u_x4790_ 0
     RHS c_e_x4791_ 0
     RHS c_u_x4792_ 0
     RHS c_e_x4793_ 0
     RHS c_u_x4794_ 0
     RHS c_e_x4795_ 0
     RHS c_u_x4796_ 0
     RHS c_e_x4797_ 0
     RHS c_u_x4798_ 0
     RHS c_e_x4799_ 0
     RHS c_u_x4800_ 0
     RHS c_e_x4801_ 0
     RHS c_u_x4802_ 0
     RHS c_e_x4803_ 0
     RHS c_u_x4804_ 0
     RHS c_e_x4805_ 0
     RHS c_u_x4806_ 0
     RHS c_e_x4807_ 0
     RHS c_u_x4808_ 0
     RHS c_e_x4809_ 0
     RHS c_u_x4810_ 0
     RHS c_e_x4811_ 0
     RHS c_u_x4812_ 0
     RHS c_e_x4813_ 0
     RHS c_u_x4814_ 0
     RHS c_e_x4815_ 0
     RHS c_u_x4816_ 0
     RHS c_e_x4817_ 0
     RHS c_u_x4818_ 0
     RHS c_e_x4819_ 0
     RHS c_u_x4820_ 0
     RHS c_e_x4821_ 0
     RHS c_u_x4822_ 0
     RHS c_e_x4823_ 0
     RHS c_u_x4824_ 0
     RHS c_e_x4825_ 0
     RHS c_u_x4826_ 0
     RHS c_u_x4827_ 0
     RHS c_u_x4828_ 0
     RHS c_u_x4829_ 0
     RHS c_u_x4830_ 0
     RHS c_u_x4831_ 0
     RHS c_u_x4832_ 0
     RHS c_u_x4833_ 0
     RHS c_u_x4834_ 0
     RHS c_u_x4835_ 0
     RHS c_u_x4836_ 0
     RHS c_u_x4837_ 0
     RHS c_u_x4838_ 0
     RHS c_u_x4839_ 0
     RHS c_u_x4840_ 0
     RHS c_u_x4841_ 0
     RHS c_u_x4842_ 0
     RHS c_u_x4843_ 0
     RHS c_u_x4844_ 0
     RHS c_u_x4845_ 0
     RHS c_u_x4846_ 0
     RHS c_u_x4847_ 0
     RHS c_u_x4848_ 0
     RHS c_u_x4849_ 0
     RHS c_u_x4850_ 0
     RHS c_u_x4851_ 0
     RHS c_u_x4852_ 0
     RHS c_u_x4853_ 0
     RHS c_u_x4854_ 0
     RHS c_u_x4855_ 0
     RHS c_u_x4856_ 0
     RHS c_u_x4857_ 0
     RHS c_u_x4858_ 0
     RHS c_u_x4859_ 0
     RHS c_u_x4860_ 0
     RHS c_u_x4861_ 0
     RHS c_u_x4862_ 0
     RHS c_u_x4863_ 0
     RHS c_u_x4864_ 0
     RHS c_u_x4865_ 0
     RHS c_u_x4866_ 0
     RHS c_u_x4867_ 0
     RHS c_u_x4868_ 0
     RHS c_u_x4869_ 0
     RHS c_u_x4870_ 0
     RHS c_u_x4871_ 0
     RHS c_u_x4872_ 0
     RHS c_u_x4873_ 0
     RHS c_u_x4874_ 0
     RHS c_u_x4875_ 0
     RHS c_u_x4876_ 0
     RHS c_u_x4877_ 0
     RHS c_u_x4878_ 0
     RHS c_u_x4879_ 0
     RHS c_u_x4880_ 0
     RHS c_u_x4881_ 0
     RHS c_u_x4882_ 0
     RHS c_u_x4883_ 0
     RHS c_u_x4884_ 0
     RHS c_u_x4885_ 0
     RHS c_u_x4886_ 0
     RHS c_u_x4887_ 0
     RHS c_u_x4888_ 0
     RHS c_u_x4889_ 0
     RHS c_u_x4890_ 0
     RHS c_u_x4891_ 0
     RHS c_u_x4892_ 0
     RHS c_u_x4893_ 0
     RHS c_u_x4894_ 0
     RHS c_u_x4895_ 0
     RHS c_u_x4896_ 0
     RHS c_u_x4897_ 0
     RHS c_u_x4898_ 0
     RHS c_u_x4899_ 0
     RHS c_u_x4900_ 0
     RHS c_u_x4901_ 0
     RHS c_u_x4902_ 0
     RHS c_u_x4903_ 0
     RHS c_u_x4904_ 0
     RHS c_u_x4905_ 0
     RHS c_u_x4906_ 0
     RHS c_u_x4907_ 0
     RHS c_u_x4908_ 0
     RHS c_u_x4909_ 0
     RHS c_u_x4910_ 0
     RHS c_u_x4911_ 0
     RHS c_u_x4912_ 0
     RHS c_u_x4913_ 0
     RHS c_u_x4914_ 0
     RHS c_u_x4915_ 0
     RHS c_u_x4916_ 0
     RHS c_u_x4917_ 0
     RHS c_u_x4918_ 0
     RHS c_u_x4919_ 0
     RHS c_u_x4920_ 0
     RHS c_u_x4921_ 0
     RHS c_u_x4922_ 0
     RHS c_u_x4923_ 0
     RHS c_u_x4924_ 0
     RHS c_u_x4925_ 0
     RHS c_u_x4926_ 0
     RHS c_u_x4927_ 0
     RHS c_u_x4928_ 0
     RHS c_u_x4929_ 0
     RHS c_u_x4930_ 0
     RHS c_u_x4931_ 0
     RHS c_u_x4932_ 0
     RHS c_u_x4933_ 0
     RHS c_u_x4934_ 0
     RHS c_u_x4935_ 0
     RHS c_u_x4936_ 0
     RHS c_u_x4937_ 0
     RHS c_u_x4938_ 0
     RHS c_u_x4939_ 0
     RHS c_u_x4940_ 0
     RHS c_u_x4941_ 0
     RHS c_u_x4942_ 0
     RHS c_u_x4943_ 0
     RHS c_u_x4944_ 0
     RHS c_u_x4945_ 0
     RHS c_u_x4946_ 0
     RHS c_u_x4947_ 0
     RHS c_u_x4948_ 0
     RHS c_u_x4949_ 0
     RHS c_u_x4950_ 0
     RHS c_u_x4951_ 0
     RHS c_u_x4952_ 0
     RHS c_u_x4953_ 0
     RHS c_u_x4954_ 0
     RHS c_u_x4955_ 0
     RHS c_u_x4956_ 0
     RHS c_u_x4957_ 0
     RHS c_u_x4958_ 0
     RHS c_u_x4959_ 0
     RHS c_u_x4960_ 0
     RHS c_u_x4961_ 0
     RHS c_u_x4962_ 0
     RHS c_u_x4963_ 0
     RHS c_u_x4964_ 0
     RHS c_u_x4965_ 0
     RHS c_u_x4966_ 0
     RHS c_u_x4967_ 0
     RHS c_u_x4968_ 0
     RHS c_u_x4969_ 0
     RHS c_u_x4970_ 0
     RHS c_u_x4971_ 0
     RHS c_u_x4972_ 0
     RHS c_u_x4973_ 0
     RHS c_u_x4974_ 0
     RHS c_u_x4975_ 0
     RHS c_u_x4976_ 0
     RHS c_u_x4977_ 0
     RHS c_u_x4978_ 0
     RHS c_u_x4979_ 0
     RHS c_u_x4980_ 0
     RHS c_u_x4981_ 0
     RHS c_u_x4982_ 0
     RHS c_u_x4983_ 0
     RHS c_u_x4984_ 0
     RHS c_u_x4985_ 0
     RHS c_u_x4986_ 0
     RHS c_u_x4987_ 0
     RHS c_u_x4988_ 0
     RHS c_u_x4989_ 0
     RHS c_u_x4990_ 0
     RHS c_u_x4991_ 0
     RHS c_u_x4992_ 0
     RHS c_u_x4993_ 0
     RHS c_u_x4994_ 0
     RHS c_u_x4995_ 0
     RHS c_u_x4996_ 0
     RHS c_u_x4997_ 0
     RHS c_u_x4998_ 0
     RHS c_u_x4999_ 0
     RHS c_u_x5000_ 0
     RHS c_u_x5001_ 0
     RHS c_u_x5002_ 0
     RHS c_u_x5003_ 0
     RHS c_u_x5004_ 0
     RHS c_u_x5005_ 0
     RHS c_u_x5006_ 0
     RHS c_u_x5007_ 0
     RHS c_u_x5008_ 0
     RHS c_u_x5009_ 0
     RHS c_u_x5010_ 0
     RHS c_u_x5011_ 0
     RHS c_u_x5012_ 0
     RHS c_u_x5013_ 0
     RHS c_u_x5014_ 0
     RHS c_u_x5015_ 0
     RHS c_u_x5016_ 0
     RHS c_u_x5017_ 0
     RHS c_u_x5018_ 0
     RHS c_u_x5019_ 0
     RHS c_u_x5020_ 0
     RHS c_u_x5021_ 0
     RHS c_u_x5022_ 0
     RHS c_u_x5023_ 0
     RHS c_u_x5024_ 0
     RHS c_u_x5025_ 0
     RHS c_u_x5026_ 0
     RHS c_u_x5027_ 0
     RHS c_u_x5028_ 0
     RHS c_u_x5029_ 0
     RHS c_u_x5030_ 0
     RHS c_u_x5031_ 0
     RHS c_u_x5032_ 0
     RHS c_u_x5033_ 0
     RHS c_u_x5034_ 0
     RHS c_u_x5035_ 0
     RHS c_u_x5036_ 0
     RHS c_u_x5037_ 0
     RHS c_u_x5038_ 0
     RHS c_u_x5039_ 0
     RHS c_u_x5040_ 0
     RHS c_u_x5041_ 0
     RHS c_u_x5042_ 0
     RHS c_u_x5043_ 0
     RHS c_u_x5044_ 0
     RHS c_u_x5045_ 0
     RHS c_u_x5046_ 0
     RHS c_u_x5047_ 0
     RHS c_u_x5048_ 0
     RHS c_u_x5049_ 0
     RHS c_u_x5050_ 0
     RHS c_u_x5051_ 0
     RHS c_u_x5052_ 0
     RHS c_u_x5053_ 0
     RHS c_u_x5054_ 0
     RHS c_u_x5055_ 0
     RHS c_u_x5056_ 0
     RHS c_u_x5057_ 0
     RHS c_u_x5058_ 0
     RHS c_u_x5059_ 0
     RHS c_u_x5060_ 0
     RHS c_u_x5061_ 0
     RHS c_u_x5062_ 0
     RHS c_u_x5063_ 0
     RHS c_u_x5064_ 0
     RHS c_u_x5065_ 0
     RHS c_u_x5066_ 0
     RHS c_u_x5067_ 0
     RHS c_u_x5068_ 0
     RHS c_u_x5069_ 0
     RHS c_u_x5070_ 0
     RHS c_u_x5071_ 0
     RHS c_u_x5072_ 0
     RHS c_u_x5073_ 0
     RHS c_u_x5074_ 0
     RHS c_u_x5075_ 0
     RHS c_u_x5076_ 0
     RHS c_u_x5077_ 0
     RHS c_u_x5078_ 0
     RHS c_u_x5079_ 0
     RHS c_u_x5080_ 0
     RHS c_u_x5081_ 0
     RHS c_u_x5082_ 0
     RHS c_u_x5083_ 0
     RHS c_u_x5084_ 0
     RHS c_u_x5085_ 0
     RHS c_u_x5086_ 0
     RHS c_u_x5087_ 0
     RHS c_u_x5088_ 0
     RHS c_u_x5089_ 0
     RHS c_u_x5090_ 0
     RHS c_u_x5091_ 0
     RHS c_u_x5092_ 0
     RHS c_u_x5093_ 0
     RHS c_u_x5094_ 0
     RHS c_u_x5095_ 0
     RHS c_u_x5096_ 0
     RHS c_u_x5097_ 0
     RHS c_u_x5098_ 0
     RHS c_u_x5099_ 0
     RHS c_u_x5100_ 0
     RHS c_u_x5101_ 0
     RHS c_u_x5102_ 0
     RHS c_u_x5103_ 0
     RHS c_u_x5104_ 0
     RHS c_u_x5105_ 0
     RHS c_u_x5106_ 0
     RHS c_u_x5107_ 0
     RHS c_u_x5108_ 0
     RHS c_u_x5109_ 0
     RHS c_u_x5110_ 0
     RHS c_u_x5111_ 0
     RHS c_u_x5112_ 0
     RHS c_u_x5113_ 0
     RHS c_u_x5114_ 0
     RHS c_u_x5115_ 0
     RHS c_u_x5116_ 0
     RHS c_u_x5117_ 0
     RHS c_u_x5118_ 0
     RHS c_u_x5119_ 0
     RHS c_u_x5120_ 0
     RHS c_u_x5121_ 0
     RHS c_u_x5122_ 0
     RHS c_u_x5123_ 0
     RHS c_u_x5124_ 0
     RHS c_u_x5125_ 0
     RHS c_u_x5126_ 0
     RHS c_u_x5127_ 0
     RHS c_u_x5128_ 0
     RHS c_u_x5129_ 0
     RHS c_u_x5130_ 0
     RHS c_u_x5131_ 0
     RHS c_u_x5132_ 0
     RHS c_u_x5133_ 0
     RHS c_u_x5134_ 0
     RHS c_u_x5135_ 0
     RHS c_u_x5136_ 0
     RHS c_u_x5137_ 0
     RHS c_u_x5138_ 0
     RHS c_u_x5139_ 0
     RHS c_u_x5140_ 0
     RHS c_u_x5141_ 0
     RHS c_u_x5142_ 0
     RHS c_u_x5143_ 0
     RHS c_u_x5144_ 0
     RHS c_u_x5145_ 0
     RHS c_u_x5146_ 0
     RHS c_u_x5147_ 0
     RHS c_u_x5148_ 0
     RHS c_u_x5149_ 0
     RHS c_u_x5150_ 0
     RHS c_u_x5151_ 0
     RHS c_u_x5152_ 0
     RHS c_u_x5153_ 0
     RHS c_u_x5154_ 0
     RHS c_u_x5155_ 0
     RHS c_u_x5156_ 0
     RHS c_u_x5157_ 0
     RHS c_u_x5158_ 0
     RHS c_u_x5159_ 0
     RHS c_u_x5160_ 0
     RHS c_u_x5161_ 0
     RHS c_u_x5162_ 0
     RHS c_u_x5163_ 0
     RHS c_u_x5164_ 0
     RHS c_u_x5165_ 0
     RHS c_u_x5166_ 0
     RHS c_u_x5167_ 0
     RHS c_u_x5168_ 0
     RHS c_u_x5169_ 0
     RHS c_u_x5170_ 0
     RHS c_u_x5171_ 0
     RHS c_u_x5172_ 0
     RHS c_u_x5173_ 0
     RHS c_u_x5174_ 0
     RHS c_u_x5175_ 0
     RHS c_u_x5176_ 0
     RHS c_u_x5177_ 0
     RHS c_u_x5178_ 0
     RHS c_u_x5179_ 0
     RHS c_u_x5180_ 0
     RHS c_u_x5181_ 0
     RHS c_u_x5182_ 0
     RHS c_u_x5183_ 0
     RHS c_u_x5184_ 0
     RHS c_u_x5185_ 0
     RHS c_u_x5186_ 0
     RHS c_u_x5187_ 0
     RHS c_u_x5188_ 0
     RHS c_u_x5189_ 0
     RHS c_u_x5190_ 0
     RHS c_u_x5191_ 0
     RHS c_u_x5192_ 0
     RHS c_u_x5193_ 0
     RHS c_u_x5194_ 0
     RHS c_u_x5195_ 0
     RHS c_u_x5196_ 0
     RHS c_u_x5197_ 0
     RHS c_u_x5198_ 0
     RHS c_u_x5199_ 0
     RHS c_u_x5200_ 0
     RHS c_u_x5201_ 0
     RHS c_u_x5202_ 0
     RHS c_u_x5203_ 0
     RHS c_u_x5204_ 0
     RHS c_u_x5205_ 0
     RHS c_u_x5206_ 0
     RHS c_u_x5207_ 0
     RHS c_u_x5208_ 0
     RHS c_u_x5209_ 0
     RHS c_u_x5210_ 0
     RHS c_u_x5211_ 0
     RHS c_u_x5212_ 0
     RHS c_u_x5213_ 0
     RHS c_u_x5214_ 0
     RHS c_u_x5215_ 0
     RHS c_u_x5216_ 0
     RHS c_u_x5217_ 0
     RHS c_u_x5218_ 0
     RHS c_u_x5219_ 0
     RHS c_u_x5220_ 0
     RHS c_u_x5221_ 0
     RHS c_u_x5222_ 0
     RHS c_u_x5223_ 0
     RHS c_u_x5224_ 0
     RHS c_u_x5225_ 0
     RHS c_u_x5226_ 0
     RHS c_u_x5227_ 0
     RHS c_u_x5228_ 0
     RHS c_u_x5229_ 0
     RHS c_u_x5230_ 0
     RHS c_u_x5231_ 0
     RHS c_u_x5232_ 0
     RHS c_u_x5233_ 0
     RHS c_u_x5234_ 0
     RHS c_u_x5235_ 0
     RHS c_u_x5236_ 0
     RHS c_u_x5237_ 0
     RHS c_u_x5238_ 0
     RHS c_u_x5239_ 0
     RHS c_u_x5240_ 0
     RHS c_u_x5241_ 0
     RHS c_u_x5242_ 0
     RHS c_u_x5243_ 0
     RHS c_u_x5244_ 0
     RHS c_u_x5245_ 0
     RHS c_u_x5246_ 0
     RHS c_u_x5247_ 0
     RHS c_u_x5248_ 0
     RHS c_u_x5249_ 0
     RHS c_u_x5250_ 0
     RHS c_u_x5251_ 0
     RHS c_u_x5252_ 0
     RHS c_u_x5253_ 0
     RHS c_u_x5254_ 0
     RHS c_u_x5255_ 0
     RHS c_u_x5256_ 0
     RHS c_u_x5257_ 0
     RHS c_u_x5258_ 0
     RHS c_u_x5259_ 0
     RHS c_u_x5260_ 0
     RHS c_u_x5261_ 0
     RHS c_u_x5262_ 0
     RHS c_u_x5263_ 0
     RHS c_u_x5264_ 0
     RHS c_u_x5265_ 0
     RHS c_u_x5266_ 0
     RHS c_u_x5267_ 0
     RHS c_u_x5268_ 0
     RHS c_u_x5269_ 0
     RHS c_u_x5270_ 0
     RHS c_u_x5271_ 0
     RHS c_u_x5272_ 0
     RHS c_u_x5273_ 0
     RHS c_u_x5274_ 0
     RHS c_u_x5275_ 0
     RHS c_u_x5276_ 0
     RHS c_u_x5277_ 0
     RHS c_u_x5278_ 0
     RHS c_u_x5279_ 0
     RHS c_u_x5280_ 0
     RHS c_u_x5281_ 0
     RHS c_u_x5282_ 0
     RHS c_u_x5283_ 0
     RHS c_u_x5284_ 0
     RHS c_u_x5285_ 0
     RHS c_u_x5286_ 0
     RHS c_u_x5287_ 0
     RHS c_u_x5288_ 0
     RHS c_u_x5289_ 0
     RHS c_u_x5290_ 0
     RHS c_u_x5291_ 0
     RHS c_u_x5292_ 0
     RHS c_u_x5293_ 0
     RHS c_u_x5294_ 0
     RHS c_u_x5295_ 0
     RHS c_u_x5296_ 0
     RHS c_u_x5297_ 0
     RHS c_u_x5298_ 0
     RHS c_u_x5299_ 0
     RHS c_u_x5300_ 0
     RHS c_u_x5301_ 0
     RHS c_u_x5302_ 0
     RHS c_u_x5303_ 0
     RHS c_u_x5304_ 0
     RHS c_u_x5305_ 0
     RHS c_u_x5306_ 0
     RHS c_u_x5307_ 0
     RHS c_u_x5308_ 0
     RHS c_u_x5309_ 0
     RHS c_u_x5310_ 0
     RHS c_u_x5311_ 0
     RHS c_u_x5312_ 0
     RHS c_u_x5313_ 0
     RHS c_u_x5314_ 0
     RHS c_u_x5315_ 0
     RHS c_u_x5316_ 0
     RHS c_u_x5317_ 0
     RHS c_u_x5318_ 0
     RHS c_u_x5319_ 0
     RHS c_u_x5320_ 0
     RHS c_u_x5321_ 0
     RHS c_u_x5322_ 0
     RHS c_u_x5323_ 0
     RHS c_u_x5324_ 0
     RHS c_u_x5325_ 0
     RHS c_u_x5326_ 0
     RHS c_u_x5327_ 0
     RHS c_u_x5328_ 0
     RHS c_u_x5329_ 0
     RHS c_u_x5330_ 0
     RHS c_u_x5331_ 0
     RHS c_u_x5332_ 0
     RHS c_u_x5333_ 0
     RHS c_u_x5334_ 0
     RHS c_u_x5335_ 0
     RHS c_u_x5336_ 0
     RHS c_u_x5337_ 0
     RHS c_u_x5338_ 0
     RHS c_u_x5339_ 0
     RHS c_u_x5340_ 0
     RHS c_u_x5341_ 0
     RHS c_u_x5342_ 0
     RHS c_u_x5343_ 0
     RHS c_u_x5344_ 0
     RHS c_u_x5345_ 0
     RHS c_u_x5346_ 0
     RHS c_u_x5347_ 0
     RHS c_u_x5348_ 0
     RHS c_u_x5349_ 0
     RHS c_u_x5350_ 0
     RHS c_u_x5351_ 0
     RHS c_u_x5352_ 0
     RHS c_u_x5353_ 0
     RHS c_u_x5354_ 0
     RHS c_u_x5355_ 0
     RHS c_u_x5356_ 0
     RHS c_u_x5357_ 0
     RHS c_u_x5358_ 0
     RHS c_u_x5359_ 0
     RHS c_u_x5360_ 0
     RHS c_u_x5361_ 0
     RHS c_u_x5362_ 0
     RHS c_u_x5363_ 0
     RHS c_u_x5364_ 0
     RHS c_u_x5365_ 0
     RHS c_u_x5366_ 0
     RHS c_u_x5367_ 0
     RHS c_u_x5368_ 0
     RHS c_u_x5369_ 0
     RHS c_u_x5370_ 0
     RHS c_u_x5371_ 0
     RHS c_u_x5372_ 0
     RHS c_u_x5373_ 0
     RHS c_u_x5374_ 0
     RHS c_u_x5375_ 0
     RHS c_u_x5376_ 0
     RHS c_u_x5377_ 0
     RHS c_u_x5378_ 0
     RHS c_u_x5379_ 0
     RHS c_u_x5380_ 0
     RHS c_u_x5381_ 0
     RHS c_u_x5382_ 0
     RHS c_u_x5383_ 0
     RHS c_u_x5384_ 0
     RHS c_u_x5385_ 0
     RHS c_u_x5386_ 0
     RHS c_u_x5387_ 0
     RHS c_u_x5388_ 0
     RHS c_u_x5389_ 0
     RHS c_u_x5390_ 0
     RHS c_u_x5391_ 0
     RHS c_u_x5392_ 0
     RHS c_u_x5393_ 0
     RHS c_u_x5394_ 0
     RHS c_u_x5395_ 0
     RHS c_u_x5396_ 0
     RHS c_u_x5397_ 0
     RHS c_u_x5398_ 0
     RHS c_u_x5399_ 0
     RHS c_u_x5400_ 0
     RHS c_u_x5401_ 0
     RHS c_u_x5402_ 0
     RHS c_u_x5403_ 0
     RHS c_u_x5404_ 0
     RHS c_u_x5405_ 0
     RHS c_u_x5406_ 0
     RHS c_u_x5407_ 0
     RHS c_u_x5408_ 0
     RHS c_u_x5409_ 0
     RHS c_u_x5410_ 0
     RHS c_u_x5411_ 0
     RHS c_u_x5412_ 0
     RHS c_u_x5413_ 0
     RHS c_u_x5414_ 0
     RHS c_u_x5415_ 0
     RHS c_u_x5416_ 0
     RHS c_u_x5417_ 0
     RHS c_u_x5418_ 0
     RHS c_u_x5419_ 0
     RHS c_u_x5420_ 0
     RHS c_u_x5421_ 0
     RHS c_u_x5422_ 0
     RHS c_u_x5423_ 0
     RHS c_u_x5424_ 0
     RHS c_u_x5425_ 0
     RHS c_u_x5426_ 0
     RHS c_u_x5427_ 0
     RHS c_u_x5428_ 0
     RHS c_u_x5429_ 0
     RHS c_u_x5430_ 0
     RHS c_u_x5431_ 0
     RHS c_u_x5432_ 0
     RHS c_u_x5433_ 0
     RHS c_u_x5434_ 0
     RHS c_u_x5435_ 0
     RHS c_u_x5436_ 0
     RHS c_u_x5437_ 0
     RHS c_u_x5438_ 0
     RHS c_u_x5439_ 0
     RHS c_u_x5440_ 0
     RHS c_u_x5441_ 0
     RHS c_u_x5442_ 0
     RHS c_u_x5443_ 0
     RHS c_u_x5444_ 0
     RHS c_u_x5445_ 0
     RHS c_u_x5446_ 0
     RHS c_u_x5447_ 0
     RHS c_u_x5448_ 0
     RHS c_u_x5449_ 0
     RHS c_u_x5450_ 0
     RHS c_u_x5451_ 0
     RHS c_u_x5452_ 0
     RHS c_u_x5453_ 0
     RHS c_u_x5454_ 0
     RHS c_u_x5455_ 0
     RHS c_u_x5456_ 0
     RHS c_u_x5457_ 0
     RHS c_u_x5458_ 0
     RHS c_u_x5459_ 0
     RHS c_u_x5460_ 0
     RHS c_u_x5461_ 0
     RHS c_u_x5462_ 0
     RHS c_u_x5463_ 0
     RHS c_u_x5464_ 0
     RHS c_u_x5465_ 0
     RHS c_u_x5466_ 0
     RHS c_u_x5467_ 0
     RHS c_u_x5468_ 0
     RHS c_u_x5469_ 0
     RHS c_u_x5470_ 0
     RHS c_u_x5471_ 0
     RHS c_u_x5472_ 0
     RHS c_u_x5473_ 0
     RHS c_u_x5474_ 0
     RHS c_u_x5475_ 0
     RHS c_u_x5476_ 0
     RHS c_u_x5477_ 0
     RHS c_u_x5478_ 0
     RHS c_u_x5479_ 0
     RHS c_u_x5480_ 0
     RHS c_u_x5481_ 0
     RHS c_u_x5482_ 0
     RHS c_u_x5483_ 0
     RHS c_u_x5484_ 0
     RHS c_u_x5485_ 0
     RHS c_u_x5486_ 0
     RHS c_u_x5487_ 0
     RHS c_u_x5488_ 0
     RHS c_u_x5489_ 0
     RHS c_u_x5490_ 0
     RHS c_u_x5491_ 0
     RHS c_u_x5492_ 0
     RHS c_u_x5493_ 0
     RHS c_u_x5494_ 0
     RHS c_u_x5495_ 0
     RHS c_u_x5496_ 0
     RHS c_u_x5497_ 0
     RHS c_u_x5498_ 0
     RHS c_u_x5499_ 0
     RHS c_u_x5500_ 0
     RHS c_u_x5501_ 0
     RHS c_u_x5502_ 0
     RHS c_u_x5503_ 0
     RHS c_u_x5504_ 0
     RHS c_u_x5505_ 0
     RHS c_u_x5506_ 0
     RHS c_u_x5507_ 0
     RHS c_u_x5508_ 0
     RHS c_u_x5509_ 0
     RHS c_u_x5510_ 0
     RHS c_u_x5511_ 0
     RHS c_u_x5512_ 0
     RHS c_u_x5513_ 0
     RHS c_u_x5514_ 0
     RHS c_u_x5515_ 0
     RHS c_u_x5516_ 0
     RHS c_u_x5517_ 0
     RHS c_u_x5518_ 0
     RHS c_u_x5519_ 0
     RHS c_u_x5520_ 0
     RHS c_u_x5521_ 0
     RHS c_u_x5522_ 0
     RHS c_u_x5523_ 0
     RHS c_u_x5524_ 0
     RHS c_u_x5525_ 0
     RHS c_u_x5526_ 0
     RHS c_u_x5527_ 0
     RHS c_u_x5528_ 0
     RHS c_u_x5529_ 0
     RHS c_u_x5530_ 0
     RHS c_u_x5531_ 0
     RHS c_u_x5532_ 0
     RHS c_u_x5533_ 0
     RHS c_u_x5534_ 0
     RHS c_u_x5535_ 0
     RHS c_u_x5536_ 0
     RHS c_u_x5537_ 0
     RHS c_u_x5538_ 0
     RHS c_u_x5539_ 0
     RHS c_u_x5540_ 0
     RHS c_u_x5541_ 0
     RHS c_u_x5542_ 0
     RHS c_u_x5543_ 0
     RHS c_u_x5544_ 0
     RHS c_u_x5545_ 0
     RHS c_u_x5546_ 0
     RHS c_u_x5547_ 0
     RHS c_u_x5548_ 0
     RHS c_u_x5549_ 0
     RHS c_u_x5550_ 0
     RHS c_u_x5551_ 0
     RHS c_u_x5552_ 0
     RHS c_u_x5553_ 0
     RHS c_u_x5554_ 0
     RHS c_u_x5555_ 0
     RHS c_u_x5556_ 0
     RHS c_u_x5557_ 0
     RHS c_u_x5558_ 0
     RHS c_u_x5559_ 0
     RHS c_u_x5560_ 0
     RHS c_u_x5561_ 0
     RHS c_u_x5562_ 0
     RHS c_u_x5563_ 0
     RHS c_u_x5564_ 0
     RHS c_u_x5565_ 0
     RHS c_u_x5566_ 0
     RHS c_u_x5567_ 0
     RHS c_u_x5568_ 0
     RHS c_u_x5569_ 0
     RHS c_u_x5570_ 0
     RHS c_u_x5571_ 0
     RHS c_u_x5572_ 0
     RHS c_u_x5573_ 0
     RHS c_u_x5574_ 0
     RHS c_u_x5575_ 0
     RHS c_u_x5576_ 0
     RHS c_u_x5577_ 0
     RHS c_u_x5578_ 0
     RHS c_u_x5579_ 0
     RHS c_u_x5580_ 0
     RHS c_u_x5581_ 0
     RHS c_u_x5582_ 0
     RHS c_u_x5583_ 0
     RHS c_u_x5584_ 0
     RHS c_u_x5585_ 0
     RHS c_u_x5586_ 0
     RHS c_u_x5587_ 0
     RHS c_u_x5588_ 0
     RHS c_u_x5589_ 0
     RHS c_u_x5590_ 0
     RHS c_u_x5591_ 0
     RHS c_u_x5592_ 0
     RHS c_u_x5593_ 0
     RHS c_u_x5594_ 0
     RHS c_u_x5595_ 0
     RHS c_u_x5596_ 0
     RHS c_u_x5597_ 0
     RHS c_u_x5598_ 0
     RHS c_u_x5599_ 0
     RHS c_u_x5600_ 0
     RHS c_u_x5601_ 0
     RHS c_u_x5602_ 0
     RHS c_u_x5603_ 0
     RHS c_u_x5604_ 0
     RHS c_u_x5605_ 0
     RHS c_u_x5606_ 0
     RHS c_u_x5607_ 0
     RHS c_u_x5608_ 0
     RHS c_u_x5609_ 0
     RHS c_u_x5610_ 0
     RHS c_u_x5611_ 0
     RHS c_u_x5612_ 0
     RHS c_u_x5613_ 0
     RHS c_u_x5614_ 0
     RHS c_u_x5615_ 0
     RHS c_u_x5616_ 0
     RHS c_u_x5617_ 0
     RHS c_u_x5618_ 0
     RHS c_u_x5619_ 0
     RHS c_u_x5620_ 0
     RHS c_u_x5621_ 0
     RHS c_u_x5622_ 0
     RHS c_u_x5623_ 0
     RHS c_u_x5624_ 0
     RHS c_u_x5625_ 0
     RHS c_u_x5626_ 0
     RHS c_u_x5627_ 0
     RHS c_u_x5628_ 0
     RHS c_u_x5629_ 0
     RHS c_u_x5630_ 0
     RHS c_u_x5631_ 0
     RHS c_u_x5632_ 0
     RHS c_u_x5633_ 0
     RHS c_u_x5634_ 0
     RHS c_u_x5635_ 0
     RHS c_u_x5636_ 0
     RHS c_u_x5637_ 0
     RHS c_u_x5638_ 0
     RHS c_u_x5639_ 0
     RHS c_u_x5640_ 0
     RHS c_u_x5641_ 0
     RHS c_u_x5642_ 0
     RHS c_u_x5643_ 0
     RHS c_u_x5644_ 0
     RHS c_u_x5645_ 0
     RHS c_u_x5646_ 0
     RHS c_u_x5647_ 0
     RHS c_u_x5648_ 0
     RHS c_u_x5649_ 0
     RHS c_u_x5650_ 0
     RHS c_u_x5651_ 0
     RHS c_u_x5652_ 0
     RHS c_u_x5653_ 0
     RHS c_u_x5654_ 0
     RHS c_u_x5655_ 0
     RHS c_u_x5656_ 0
     RHS c_u_x5657_ 0
     RHS c_u_x5658_ 0
     RHS c_u_x5659_ 0
     RHS c_u_x5660_ 0
     RHS c_u_x5661_ 0
     RHS c_u_x5662_ 0
     RHS c_u_x5663_ 0
     RHS c_u_x5664_ 0
     RHS c_u_x5665_ 0
     RHS c_u_x5666_ 0
     RHS c_u_x5667_ 0
     RHS c_u_x5668_ 0
     RHS c_u_x5669_ 0
     RHS c_u_x5670_ 0
     RHS c_u_x5671_ 0
     RHS c_u_x5672_ 0
     RHS c_u_x5673_ 0
     RHS c_u_x5674_ 0
     RHS c_u_x5675_ 0
     RHS c_u_x5676_ 0
     RHS c_u_x5677_ 0
     RHS c_u_x5678_ 0
     RHS c_u_x5679_ 0
     RHS c_u_x5680_ 0
     RHS c_u_x5681_ 0
     RHS c_u_x5682_ 0
     RHS c_u_x5683_ 0
     RHS c_u_x5684_ 0
     RHS c_u_x5685_ 0
     RHS c_u_x5686_ 0
     RHS c_u_x5687_ 0
     RHS c_u_x5688_ 0
     RHS c_u_x5689_ 0
     RHS c_u_x5690_ 0
     RHS c_u_x5691_ 0
     RHS c_u_x5692_ 0
     RHS c_u_x5693_ 0
     RHS c_u_x5694_ 0
     RHS c_u_x5695_ 0
     RHS c_u_x5696_ 0
     RHS c_u_x5697_ 0
     RHS c_u_x5698_ 0
     RHS c_u_x5699_ 0
     RHS c_u_x5700_ 0
     RHS c_u_x5701_ 0
     RHS c_u_x5702_ 0
     RHS c_u_x5703_ 0
     RHS c_u_x5704_ 0
     RHS c_u_x5705_ 0
     RHS c_u_x5706_ 0
     RHS c_u_x5707_ 0
     RHS c_u_x5708_ 0
     RHS c_u_x5709_ 0
     RHS c_u_x5710_ 0
     RHS c_u_x5711_ 0
     RHS c_u_x5712_ 0
     RHS c_u_x5713_ 0
     RHS c_u_x5714_ 0
     RHS c_u_x5715_ 0
     RHS c_u_x5716_ 0
     RHS c_u_x5717_ 0
     RHS c_u_x5718_ 0
     RHS c_u_x5719_ 0
     RHS c_u_x5720_ 0
     RHS c_u_x5721_ 0
     RHS c_u_x5722_ 0
     RHS c_u_x5723_ 0
     RHS c_u_x5724_ 0
     RHS c_u_x5725_ 0
     RHS c_u_x5726_ 0
     RHS c_u_x5727_ 0
     RHS c_u_x5728_ 0
     RHS c_u_x5729_ 0
     RHS c_u_x5730_ 0
     RHS c_u_x5731_ 0
     RHS c_u_x5732_ 0
     RHS c_u_x5733_ 0
     RHS c_u_x5734_ 0
     RHS c_u_x5735_ 0
     RHS c_u_x5736_ 0
     RHS c_u_x5737_ 0
     RHS c_u_x5738_ 0
     RHS c_u_x5739_ 0
     RHS c_u_x5740_ 0
     RHS c_u_x5741_ 0
     RHS c_u_x5742_ 0
     RHS c_u_x5743_ 0
     RHS c_u_x5744_ 0
     RHS c_u_x5745_ 0
     RHS c_u_x5746_ 0
     RHS c_u_x5747_ 0
     RHS c_u_x5748_ 0
     RHS c_u_x5749_ 0
     RHS c_u_x5750_ 0
     RHS c_u_x5751_ 0
     RHS c_u_x5752_ 0
     RHS c_u_x5753_ 0
     RHS c_u_x5754_ 0
     RHS c_u_x5755_ 0
     RHS c_u_x5756_ 0
     RHS c_u_x5757_ 0
     RHS c_u_x5758_ 0
     RHS c_u_x5759_ 0
     RHS c_u_x5760_ 0
     RHS c_u_x5761_ 0
     RHS c_u_x5762_ 0
     RHS c_u_x5763_ 0
     RHS c_u_x5764_ 0
     RHS c_u_x5765_ 0
     RHS c_u_x5766_ 0
     RHS c_u_x5767_ 0
     RHS c_u_x5768_ 0
     RHS c_u_x5769_ 0
     RHS c_u_x5770_ 0
     RHS c_u_x5771_ 0
     RHS c_u_x5772_ 0
     RHS c_u_x5773_ 0
     RHS c_u_x5774_ 0
     RHS c_u_x5775_ 0
     RHS c_u_x5776_ 0
     RHS c_u_x5777_ 0
     RHS c_u_x5778_ 0
     RHS c_u_x5779_ 0
     RHS c_u_x5780_ 0
     RHS c_u_x5781_ 0
     RHS c_u_x5782_ 0
     RHS c_u_x5783_ 0
     RHS c_u_x5784_ 0
     RHS c_u_x5785_ 0
     RHS c_u_x5786_ 0
     RHS c_u_x5787_ 0
     RHS c_u_x5788_ 0
     RHS c_u_x5789_ 0
     RHS c_u_x5790_ 0
     RHS c_u_x5791_ 0
     RHS c_u_x5792_ 0
     RHS c_u_x5793_ 0
     RHS c_u_x5794_ 0
     RHS c_u_x5795_ 0
     RHS c_u_x5796_ 0
     RHS c_u_x5797_ 0
     RHS c_u_x5798_ 0
     RHS c_u_x5799_ 0
     RHS c_u_x5800_ 0
     RHS c_u_x5801_ 0
     RHS c_u_x5802_ 0
     RHS c_u_x5803_ 0
     RHS c_u_x5804_ 0
     RHS c_u_x5805_ 0
     RHS c_u_x5806_ 0
     RHS c_u_x5807_ 0
     RHS c_u_x5808_ 0
     RHS c_u_x5809_ 0
     RHS c_u_x5810_ 0
     RHS c_u_x5811_ 0
     RHS c_u_x5812_ 0
     RHS c_u_x5813_ 0
     RHS c_u_x5814_ 0
     RHS c_u_x5815_ 0
     RHS c_u_x5816_ 0
     RHS c_u_x5817_ 0
     RHS c_u_x5818_ 0
     RHS c_u_x5819_ 0
     RHS c_u_x5820_ 0
     RHS c_u_x5821_ 0
     RHS c_u_x5822_ 0
     RHS c_u_x5823_ 0
     RHS c_u_x5824_ 0
     RHS c_u_x5825_ 0
     RHS c_u_x5826_ 0
     RHS c_u_x5827_ 0
     RHS c_u_x5828_ 0
     RHS c_u_x5829_ 0
     RHS c_u_x5830_ 0
     RHS c_u_x5831_ 0
     RHS c_u_x5832_ 0
     RHS c_u_x5833_ 0
     RHS c_u_x5834_ 0
     RHS c_u_x5835_ 0
     RHS c_u_x5836_ 0
     RHS c_u_x5837_ 0
     RHS c_u_x5838_ 0
     RHS c_u_x5839_ 0
     RHS c_u_x5840_ 0
     RHS c_u_x5841_ 0
     RHS c_u_x5842_ 0
     RHS c_u_x5843_ 0
     RHS c_u_x5844_ 0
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
 BV BOUND x99
 BV BOUND x100
 BV BOUND x101
 BV BOUND x102
 BV BOUND x103
 BV BOUND x104
 BV BOUND x105
 BV BOUND x106
 BV BOUND x107
 BV BOUND x108
 BV BOUND x109
 BV BOUND x110
 BV BOUND x111
 BV BOUND x112
 BV BOUND x113
 BV BOUND x114
 BV BOUND x115
 BV BOUND x116
 BV BOUND x117
 BV BOUND x118
 BV BOUND x119
 BV BOUND x120
 BV BOUND x121
 BV BOUND x122
 BV BOUND x123
 BV BOUND x124
 BV BOUND x125
 BV BOUND x126
 BV BOUND x127
 BV BOUND x128
 BV BOUND x129
 BV BOUND x130
 BV BOUND x131
 BV BOUND x132
 BV BOUND x133
 BV BOUND x134
 BV BOUND x135
 BV BOUND x136
 BV BOUND x137
 BV BOUND x138
 BV BOUND x139
 BV BOUND x140
 BV BOUND x141
 BV BOUND x142
 BV BOUND x143
 BV BOUND x144
 BV BOUND x145
 BV BOUND x146
 BV BOUND x147
 BV BOUND x148
 BV BOUND x149
 BV BOUND x150
 BV BOUND x151
 BV BOUND x152
 BV BOUND x153
 BV BOUND x154
 BV BOUND x155
 BV BOUND x156
 BV BOUND x157
 BV BOUND x158
 BV BOUND x159
 BV BOUND x160
 BV BOUND x161
 BV BOUND x162
 BV BOUND x163
 BV BOUND x164
 BV BOUND x165
 BV BOUND x166
 BV BOUND x167
 BV BOUND x168
 BV BOUND x169
 BV BOUND x170
 BV BOUND x171
 BV BOUND x172
 BV BOUND x173
 BV BOUND x174
 BV BOUND x175
 BV BOUND x176
 BV BOUND x177
 BV BOUND x178
 BV BOUND x179
 BV BOUND x180
 BV BOUND x181
 BV BOUND x182
 BV BOUND x183
 BV BOUND x184
 BV BOUND x185
 BV BOUND x186
 BV BOUND x187
 BV BOUND x188
 BV BOUND x189
 BV BOUND x190
 BV BOUND x191
 BV BOUND x192
 BV BOUND x193
 BV BOUND x194
 BV BOUND x195
 BV BOUND x196
 BV BOUND x197
 BV BOUND x198
 BV BOUND x199
 BV BOUND x200
 BV BOUND x201
 BV BOUND x202
 BV BOUND x203
 BV BOUND x204
 BV BOUND x205
 BV BOUND x206
 BV BOUND x207
 BV BOUND x208
 BV BOUND x209
 BV BOUND x210
 BV BOUND x211
 BV BOUND x212
 BV BOUND x213
 BV BOUND x214
 BV BOUND x215
 BV BOUND x216
 BV BOUND x217
 BV BOUND x218
 BV BOUND x219
 BV BOUND x220
 BV BOUND x221
 BV BOUND x222
 BV BOUND x223
 BV BOUND x224
 BV BOUND x225
 BV BOUND x226
 BV BOUND x227
 BV BOUND x228
 BV BOUND x229
 BV BOUND x230
 BV BOUND x231
 BV BOUND x232
 BV BOUND x233
 BV BOUND x234
 BV BOUND x235
 BV BOUND x236
 BV BOUND x237
 BV BOUND x238
 BV BOUND x239
 BV BOUND x240
 BV BOUND x241
 BV BOUND x242
 BV BOUND x243
 BV BOUND x244
 BV BOUND x245
 BV BOUND x246
 BV BOUND x247
 BV BOUND x248
 BV BOUND x249
 BV BOUND x250
 BV BOUND x251
 BV BOUND x252
 BV BOUND x253
 BV BOUND x254
 BV BOUND x255
 BV BOUND x256
 BV BOUND x257
 BV BOUND x258
 BV BOUND x259
 BV BOUND x260
 BV BOUND x261
 BV BOUND x262
 BV BOUND x263
 BV BOUND x264
 BV BOUND x265
 BV BOUND x266
 BV BOUND x267
 BV BOUND x268
 BV BOUND x269
 BV BOUND x270
 BV BOUND x271
 BV BOUND x272
 BV BOUND x273
 BV BOUND x274
 BV BOUND x275
 BV BOUND x276
 BV BOUND x277
 BV BOUND x278
 BV BOUND x279
 BV BOUND x280
 BV BOUND x281
 BV BOUND x282
 BV BOUND x283
 BV BOUND x284
 BV BOUND x285
 BV BOUND x286
 BV BOUND x287
 BV BOUND x288
 BV BOUND x289
 BV BOUND x290
 BV BOUND x291
 BV BOUND x292
 BV BOUND x293
 BV BOUND x294
 BV BOUND x295
 BV BOUND x296
 BV BOUND x297
 BV BOUND x298
 BV BOUND x299
 BV BOUND x300
 BV BOUND x301
 BV BOUND x302
 BV BOUND x303
 BV BOUND x304
 BV BOUND x305
 BV BOUND x306
 BV BOUND x307
 BV BOUND x308
 BV BOUND x309
 BV BOUND x310
 BV BOUND x311
 BV BOUND x312
 BV BOUND x313
 BV BOUND x314
 BV BOUND x315
 BV BOUND x316
 BV BOUND x317
 BV BOUND x318
 BV BOUND x319
 BV BOUND x320
 BV BOUND x321
 BV BOUND x322
 BV BOUND x323
 BV BOUND x324
 BV BOUND x325
 BV BOUND x326
 BV BOUND x327
 BV BOUND x328
 BV BOUND x329
 BV BOUND x330
 BV BOUND x331
 BV BOUND x332
 BV BOUND x333
 BV BOUND x334
 BV BOUND x335
 BV BOUND x336
 BV BOUND x337
 BV BOUND x338
 BV BOUND x339
 BV BOUND x340
 BV BOUND x341
 BV BOUND x342
 BV BOUND x343
 BV BOUND x344
 BV BOUND x345
 BV BOUND x346
 BV BOUND x347
 BV BOUND x348
 BV BOUND x349
 BV BOUND x350
 BV BOUND x351
 BV BOUND x352
 BV BOUND x353
 BV BOUND x354
 BV BOUND x355
 BV BOUND x356
 BV BOUND x357
 BV BOUND x358
 BV BOUND x359
 BV BOUND x360
 BV BOUND x361
 BV BOUND x362
 BV BOUND x363
 BV BOUND x364
 BV BOUND x365
 BV BOUND x366
 BV BOUND x367
 BV BOUND x368
 BV BOUND x369
 BV BOUND x370
 BV BOUND x371
 BV BOUND x372
 BV BOUND x373
 BV BOUND x374
 BV BOUND x375
 BV BOUND x376
 BV BOUND x377
 BV BOUND x378
 BV BOUND x379
 BV BOUND x380
 BV BOUND x381
 BV BOUND x382
 BV BOUND x383
 BV BOUND x384
 BV BOUND x385
 BV BOUND x386
 BV BOUND x387
 BV BOUND x388
 BV BOUND x389
 BV BOUND x390
 BV BOUND x391
 BV BOUND x392
 BV BOUND x393
 BV BOUND x394
 BV BOUND x395
 BV BOUND x396
 BV BOUND x397
 BV BOUND x398
 BV BOUND x399
 BV BOUND x400
 BV BOUND x401
 BV BOUND x402
 BV BOUND x403
 BV BOUND x404
 BV BOUND x405
 BV BOUND x406
 BV BOUND x407
 BV BOUND x408
 BV BOUND x409
 BV BOUND x410
 BV BOUND x411
 BV BOUND x412
 BV BOUND x413
 BV BOUND x414
 BV BOUND x415
 BV BOUND x416
 BV BOUND x417
 BV BOUND x418
 BV BOUND x419
 BV BOUND x420
 BV BOUND x421
 BV BOUND x422
 BV BOUND x423
 BV BOUND x424
 BV BOUND x425
 BV BOUND x426
 BV BOUND x427
 BV BOUND x428
 BV BOUND x429
 BV BOUND x430
 BV BOUND x431
 BV BOUND x432
 BV BOUND x433
 BV BOUND x434
 BV BOUND x435
 BV BOUND x436
 BV BOUND x437
 BV BOUND x438
 BV BOUND x439
 BV BOUND x440
 BV BOUND x441
 BV BOUND x442
 BV BOUND x443
 BV BOUND x444
 BV BOUND x445
 BV BOUND x446
 BV BOUND x447
 BV BOUND x448
 BV BOUND x449
 BV BOUND x450
 BV BOUND x451
 BV BOUND x452
 BV BOUND x453
 BV BOUND x454
 BV BOUND x455
 BV BOUND x456
 BV BOUND x457
 BV BOUND x458
 BV BOUND x459
 BV BOUND x460
 BV BOUND x461
 BV BOUND x462
 BV BOUND x463
 BV BOUND x464
 BV BOUND x465
 BV BOUND x466
 BV BOUND x467
 BV BOUND x468
 BV BOUND x469
 BV BOUND x470
 BV BOUND x471
 BV BOUND x472
 BV BOUND x473
 BV BOUND x474
 BV BOUND x475
 BV BOUND x476
 BV BOUND x477
 BV BOUND x478
 BV BOUND x479
 BV BOUND x480
 BV BOUND x481
 BV BOUND x482
 BV BOUND x483
 BV BOUND x484
 BV BOUND x485
 BV BOUND x486
 BV BOUND x487
 BV BOUND x488
 BV BOUND x489
 BV BOUND x490
 BV BOUND x491
 BV BOUND x492
 BV BOUND x493
 BV BOUND x494
 BV BOUND x495
 BV BOUND x496
 BV BOUND x497
 BV BOUND x498
 BV BOUND x499
 BV BOUND x500
 BV BOUND x501
 BV BOUND x502
 BV BOUND x503
 BV BOUND x504
 BV BOUND x505
 BV BOUND x506
 BV BOUND x507
 BV BOUND x508
 BV BOUND x509
 BV BOUND x510
 BV BOUND x511
 BV BOUND x512
 BV BOUND x513
 BV BOUND x514
 BV BOUND x515
 BV BOUND x516
 BV BOUND x517
 BV BOUND x518
 BV BOUND x519
 BV BOUND x520
 BV BOUND x521
 BV BOUND x522
 BV BOUND x523
 BV BOUND x524
 BV BOUND x525
 BV BOUND x526
 BV BOUND x527
 BV BOUND x528
 BV BOUND x529
 BV BOUND x530
 BV BOUND x531
 BV BOUND x532
 BV BOUND x533
 BV BOUND x534
 BV BOUND x535
 BV BOUND x536
 BV BOUND x537
 BV BOUND x538
 BV BOUND x539
 BV BOUND x540
 BV BOUND x541
 BV BOUND x542
 BV BOUND x543
 BV BOUND x544
 BV BOUND x545
 BV BOUND x546
 BV BOUND x547
 BV BOUND x548
 BV BOUND x549
 BV BOUND x550
 BV BOUND x551
 BV BOUND x552
 BV BOUND x553
 BV BOUND x554
 BV BOUND x555
 BV BOUND x556
 BV BOUND x557
 BV BOUND x558
 BV BOUND x559
 BV BOUND x560
 BV BOUND x561
 BV BOUND x562
 BV BOUND x563
 BV BOUND x564
 BV BOUND x565
 BV BOUND x566
 BV BOUND x567
 BV BOUND x568
 BV BOUND x569
 BV BOUND x570
 BV BOUND x571
 BV BOUND x572
 BV BOUND x573
 BV BOUND x574
 BV BOUND x575
 BV BOUND x576
 BV BOUND x577
 BV BOUND x578
 BV BOUND x579
 BV BOUND x580
 BV BOUND x581
 BV BOUND x582
 BV BOUND x583
 BV BOUND x584
 BV BOUND x585
 BV BOUND x586
 BV BOUND x587
 BV BOUND x588
 BV BOUND x589
 BV BOUND x590
 BV BOUND x591
 BV BOUND x592
 BV BOUND x593
 BV BOUND x594
 BV BOUND x595
 BV BOUND x596
 BV BOUND x597
 BV BOUND x598
 BV BOUND x599
 BV BOUND x600
 BV BOUND x601
 BV BOUND x602
 BV BOUND x603
 BV BOUND x604
 BV BOUND x605
 BV BOUND x606
 BV BOUND x607
 BV BOUND x608
 BV BOUND x609
 BV BOUND x610
 BV BOUND x611
 BV BOUND x612
 BV BOUND x613
 BV BOUND x614
 BV BOUND x615
 BV BOUND x616
 BV BOUND x617
 BV BOUND x618
 BV BOUND x619
 BV BOUND x620
 BV BOUND x621
 BV BOUND x622
 BV BOUND x623
 BV BOUND x624
 BV BOUND x625
 BV BOUND x626
 BV BOUND x627
 BV BOUND x628
 BV BOUND x629
 BV BOUND x630
 BV BOUND x631
 BV BOUND x632
 BV BOUND x633
 BV BOUND x634
 BV BOUND x635
 BV BOUND x636
 BV BOUND x637
 BV BOUND x638
 BV BOUND x639
 BV BOUND x640
 BV BOUND x641
 BV BOUND x642
 BV BOUND x643
 BV BOUND x644
 BV BOUND x645
 BV BOUND x646
 BV BOUND x647
 BV BOUND x648
 BV BOUND x649
 BV BOUND x650
 BV BOUND x651
 BV BOUND x652
 BV BOUND x653
 BV BOUND x654
 BV BOUND x655
 BV BOUND x656
 BV BOUND x657
 BV BOUND x658
 BV BOUND x659
 BV BOUND x660
 BV BOUND x661
 BV BOUND x662
 BV BOUND x663
 BV BOUND x664
 BV BOUND x665
 BV BOUND x666
 BV BOUND x667
 BV BOUND x668
 BV BOUND x669
 BV BOUND x670
 BV BOUND x671
 BV BOUND x672
 BV BOUND x673
 BV BOUND x674
 BV BOUND x675
 BV BOUND x676
 BV BOUND x677
 BV BOUND x678
 BV BOUND x679
 BV BOUND x680
 BV BOUND x681
 BV BOUND x682
 BV BOUND x683
 BV BOUND x684
 BV BOUND x685
 BV BOUND x686
 BV BOUND x687
 BV BOUND x688
 BV BOUND x689
 BV BOUND x690
 BV BOUND x691
 BV BOUND x692
 BV BOUND x693
 BV BOUND x694
 BV BOUND x695
 BV BOUND x696
 BV BOUND x697
 BV BOUND x698
 BV BOUND x699
 BV BOUND x700
 BV BOUND x701
 BV BOUND x702
 BV BOUND x703
 BV BOUND x704
 BV BOUND x705
 BV BOUND x706
 BV BOUND x707
 BV BOUND x708
 BV BOUND x709
 BV BOUND x710
 BV BOUND x711
 BV BOUND x712
 BV BOUND x713
 BV BOUND x714
 BV BOUND x715
 BV BOUND x716
 BV BOUND x717
 BV BOUND x718
 BV BOUND x719
 BV BOUND x720
 BV BOUND x721
 BV BOUND x722
 BV BOUND x723
 BV BOUND x724
 BV BOUND x725
 BV BOUND x726
 BV BOUND x727
 BV BOUND x728
 BV BOUND x729
 BV BOUND x730
 BV BOUND x731
 BV BOUND x732
 BV BOUND x733
 BV BOUND x734
 BV BOUND x735
 BV BOUND x736
 BV BOUND x737
 BV BOUND x738
 BV BOUND x739
 BV BOUND x740
 BV BOUND x741
 BV BOUND x742
 BV BOUND x743
 BV BOUND x744
 BV BOUND x745
 BV BOUND x746
 BV BOUND x747
 BV BOUND x748
 BV BOUND x749
 BV BOUND x750
 BV BOUND x751
 BV BOUND x752
 BV BOUND x753
 BV BOUND x754
 BV BOUND x755
 BV BOUND x756
 BV BOUND x757
 BV BOUND x758
 BV BOUND x759
 BV BOUND x760
 BV BOUND x761
 BV BOUND x762
 BV BOUND x763
 BV BOUND x764
 BV BOUND x765
 BV BOUND x766
 BV BOUND x767
 BV BOUND x768
 BV BOUND x769
 BV BOUND x770
 BV BOUND x771
 BV BOUND x772
 BV BOUND x773
 BV BOUND x774
 BV BOUND x775
 BV BOUND x776
 BV BOUND x777
 BV BOUND x778
 BV BOUND x779
 BV BOUND x780
 BV BOUND x781
 BV BOUND x782
 BV BOUND x783
 BV BOUND x784
 BV BOUND x785
 BV BOUND x786
 BV BOUND x787
 BV BOUND x788
 BV BOUND x789
 BV BOUND x790
 BV BOUND x791
 BV BOUND x792
 BV BOUND x793
 BV BOUND x794
 BV BOUND x795
 BV BOUND x796
 BV BOUND x797
 BV BOUND x798
 BV BOUND x799
 BV BOUND x800
 BV BOUND x801
 BV BOUND x802
 BV BOUND x803
 BV BOUND x804
 BV BOUND x805
 BV BOUND x806
 BV BOUND x807
 BV BOUND x808
 BV BOUND x809
 BV BOUND x810
 BV BOUND x811
 BV BOUND x812
 BV BOUND x813
 BV BOUND x814
 BV BOUND x815
 BV BOUND x816
 BV BOUND x817
 BV BOUND x818
 BV BOUND x819
 BV BOUND x820
 BV BOUND x821
 BV BOUND x822
 BV BOUND x823
 BV BOUND x824
 BV BOUND x825
 BV BOUND x826
 BV BOUND x827
 BV BOUND x828
 BV BOUND x829
 BV BOUND x830
 BV BOUND x831
 BV BOUND x832
 BV BOUND x833
 BV BOUND x834
 BV BOUND x835
 BV BOUND x836
 BV BOUND x837
 BV BOUND x838
 BV BOUND x839
 BV BOUND x840
 BV BOUND x841
 BV BOUND x842
 BV BOUND x843
 BV BOUND x844
 BV BOUND x845
 BV BOUND x846
 BV BOUND x847
 BV BOUND x848
 BV BOUND x849
 BV BOUND x850
 BV BOUND x851
 BV BOUND x852
 BV BOUND x853
 BV BOUND x854
 BV BOUND x855
 BV BOUND x856
 BV BOUND x857
 BV BOUND x858
 BV BOUND x859
 BV BOUND x860
 BV BOUND x861
 BV BOUND x862
 BV BOUND x863
 BV BOUND x864
 BV BOUND x865
 BV BOUND x866
 BV BOUND x867
 BV BOUND x868
 BV BOUND x869
 BV BOUND x870
 BV BOUND x871
 BV BOUND x872
 BV BOUND x873
 BV BOUND x874
 BV BOUND x875
 BV BOUND x876
 BV BOUND x877
 BV BOUND x878
 BV BOUND x879
 BV BOUND x880
 BV BOUND x881
 BV BOUND x882
 BV BOUND x883
 BV BOUND x884
 BV BOUND x885
 BV BOUND x886
 BV BOUND x887
 BV BOUND x888
 BV BOUND x889
 BV BOUND x890
 BV BOUND x891
 BV BOUND x892
 BV BOUND x893
 BV BOUND x894
 BV BOUND x895
 BV BOUND x896
 BV BOUND x897
 BV BOUND x898
 BV BOUND x899
 BV BOUND x900
 BV BOUND x901
 BV BOUND x902
 BV BOUND x903
 BV BOUND x904
 BV BOUND x905
 BV BOUND x906
 BV BOUND x907
 BV BOUND x908
 BV BOUND x909
 BV BOUND x910
 BV BOUND x911
 BV BOUND x912
 BV BOUND x913
 BV BOUND x914
 BV BOUND x915
 BV BOUND x916
 BV BOUND x917
 BV BOUND x918
 BV BOUND x919
 BV BOUND x920
 BV BOUND x921
 BV BOUND x922
 BV BOUND x923
 BV BOUND x924
 BV BOUND x925
 BV BOUND x926
 BV BOUND x927
 BV BOUND x928
 BV BOUND x929
 BV BOUND x930
 BV BOUND x931
 BV BOUND x932
 BV BOUND x933
 BV BOUND x934
 BV BOUND x935
 BV BOUND x936
 BV BOUND x937
 BV BOUND x938
 BV BOUND x939
 BV BOUND x940
 BV BOUND x941
 BV BOUND x942
 BV BOUND x943
 BV BOUND x944
 BV BOUND x945
 BV BOUND x946
 BV BOUND x947
 BV BOUND x948
 BV BOUND x949
 BV BOUND x950
 BV BOUND x951
 BV BOUND x952
 BV BOUND x953
 BV BOUND x954
 BV BOUND x955
 BV BOUND x956
 BV BOUND x957
 BV BOUND x958
 BV BOUND x959
 BV BOUND x960
 BV BOUND x961
 BV BOUND x962
 BV BOUND x963
 BV BOUND x964
 BV BOUND x965
 BV BOUND x966
 BV BOUND x967
 BV BOUND x968
 BV BOUND x969
 BV BOUND x970
 BV BOUND x971
 BV BOUND x972
 BV BOUND x973
 BV BOUND x974
 BV BOUND x975
 BV BOUND x976
 BV BOUND x977
 BV BOUND x978
 BV BOUND x979
 BV BOUND x980
 BV BOUND x981
 BV BOUND x982
 BV BOUND x983
 BV BOUND x984
 BV BOUND x985
 BV BOUND x986
 BV BOUND x987
 BV BOUND x988
 BV BOUND x989
 BV BOUND x990
 BV BOUND x991
 BV BOUND x992
 BV BOUND x993
 BV BOUND x994
 BV BOUND x995
 BV BOUND x996
 BV BOUND x997
 BV BOUND x998
 BV BOUND x999
 BV BOUND x1000
 BV BOUND x1001
 BV BOUND x1002
 BV BOUND x1003
 BV BOUND x1004
 BV BOUND x1005
 BV BOUND x1006
 BV BOUND x1007
 BV BOUND x1008
 BV BOUND x1009
 BV BOUND x1010
 BV BOUND x1011
 BV BOUND x1012
 BV BOUND x1013
 BV BOUND x1014
 BV BOUND x1015
 BV BOUND x1016
 BV BOUND x1017
 BV BOUND x1018
 BV BOUND x1019
 BV BOUND x1020
 BV BOUND x1021
 BV BOUND x1022
 BV BOUND x1023
 BV BOUND x1024
 BV BOUND x1025
 BV BOUND x1026
 BV BOUND x1027
 BV BOUND x1028
 BV BOUND x1029
 BV BOUND x1030
 BV BOUND x1031
 BV BOUND x1032
 BV BOUND x1033
 BV BOUND x1034
 BV BOUND x1035
 BV BOUND x1036
 BV BOUND x1037
 BV BOUND x1038
 BV BOUND x1039
 BV BOUND x1040
 BV BOUND x1041
 BV BOUND x1042
 BV BOUND x1043
 BV BOUND x1044
 BV BOUND x1045
 BV BOUND x1046
 BV BOUND x1047
 BV BOUND x1048
 BV BOUND x1049
 BV BOUND x1050
 BV BOUND x1051
 BV BOUND x1052
 BV BOUND x1053
 BV BOUND x1054
 BV BOUND x1055
 BV BOUND x1056
 BV BOUND x1057
 BV BOUND x1058
 BV BOUND x1059
 BV BOUND x1060
 BV BOUND x1061
 BV BOUND x1062
 BV BOUND x1063
 BV BOUND x1064
 BV BOUND x1065
 BV BOUND x1066
 BV BOUND x1067
 BV BOUND x1068
 BV BOUND x1069
 BV BOUND x1070
 BV BOUND x1071
 BV BOUND x1072
 BV BOUND x1073
 BV BOUND x1074
 BV BOUND x1075
 BV BOUND x1076
 BV BOUND x1077
 BV BOUND x1078
 BV BOUND x1079
 BV BOUND x1080
 BV BOUND x1081
 BV BOUND x1082
 BV BOUND x1083
 BV BOUND x1084
 BV BOUND x1085
 BV BOUND x1086
 BV BOUND x1087
 BV BOUND x1088
 BV BOUND x1089
 BV BOUND x1090
 BV BOUND x1091
 BV BOUND x1092
 BV BOUND x1093
 BV BOUND x1094
 BV BOUND x1095
 BV BOUND x1096
 BV BOUND x1097
 BV BOUND x1098
 BV BOUND x1099
 BV BOUND x1100
 BV BOUND x1101
 BV BOUND x1102
 BV BOUND x1103
 BV BOUND x1104
 BV BOUND x1105
 BV BOUND x1106
 BV BOUND x1107
 BV BOUND x1108
 BV BOUND x1109
 BV BOUND x1110
 BV BOUND x1111
 BV BOUND x1112
 BV BOUND x1113
 BV BOUND x1114
 BV BOUND x1115
 BV BOUND x1116
 BV BOUND x1117
 BV BOUND x1118
 BV BOUND x1119
 BV BOUND x1120
 BV BOUND x1121
 BV BOUND x1122
 BV BOUND x1123
 BV BOUND x1124
 BV BOUND x1125
 BV BOUND x1126
 BV BOUND x1127
 BV BOUND x1128
 BV BOUND x1129
 BV BOUND x1130
 BV BOUND x1131
 BV BOUND x1132
 BV BOUND x1133
 BV BOUND x1134
 BV BOUND x1135
 BV BOUND x1136
 BV BOUND x1137
 BV BOUND x1138
 BV BOUND x1139
 BV BOUND x1140
 BV BOUND x1141
 BV BOUND x1142
 BV BOUND x1143
 BV BOUND x1144
 BV BOUND x1145
 BV BOUND x1146
 BV BOUND x1147
 BV BOUND x1148
 BV BOUND x1149
 BV BOUND x1150
 BV BOUND x1151
 BV BOUND x1152
 BV BOUND x1153
 BV BOUND x1154
 BV BOUND x1155
 BV BOUND x1156
 BV BOUND x1157
 BV BOUND x1158
 BV BOUND x1159
 BV BOUND x1160
 BV BOUND x1161
 BV BOUND x1162
 BV BOUND x1163
 BV BOUND x1164
 BV BOUND x1165
 BV BOUND x1166
 BV BOUND x1167
 BV BOUND x1168
 BV BOUND x1169
 BV BOUND x1170
 BV BOUND x1171
 BV BOUND x1172
 BV BOUND x1173
 BV BOUND x1174
 BV BOUND x1175
 BV BOUND x1176
 BV BOUND x1177
 BV BOUND x1178
 BV BOUND x1179
 BV BOUND x1180
 BV BOUND x1181
 BV BOUND x1182
 BV BOUND x1183
 BV BOUND x1184
 BV BOUND x1185
 BV BOUND x1186
 BV BOUND x1187
 BV BOUND x1188
 BV BOUND x1189
 BV BOUND x1190
 BV BOUND x1191
 BV BOUND x1192
 BV BOUND x1193
 BV BOUND x1194
 BV BOUND x1195
 BV BOUND x1196
 BV BOUND x1197
 BV BOUND x1198
 BV BOUND x1199
 BV BOUND x1200
 BV BOUND x1201
 BV BOUND x1202
 BV BOUND x1203
 BV BOUND x1204
 BV BOUND x1205
 BV BOUND x1206
 BV BOUND x1207
 BV BOUND x1208
 BV BOUND x1209
 BV BOUND x1210
 BV BOUND x1211
 BV BOUND x1212
 BV BOUND x1213
 BV BOUND x1214
 BV BOUND x1215
 BV BOUND x1216
 BV BOUND x1217
 BV BOUND x1218
 BV BOUND x1219
 BV BOUND x1220
 BV BOUND x1221
 BV BOUND x1222
 BV BOUND x1223
 BV BOUND x1224
 BV BOUND x1225
 BV BOUND x1226
 BV BOUND x1227
 BV BOUND x1228
 BV BOUND x1229
 BV BOUND x1230
 BV BOUND x1231
 BV BOUND x1232
 BV BOUND x1233
 BV BOUND x1234
 BV BOUND x1235
 BV BOUND x1236
 BV BOUND x1237
 BV BOUND x1238
 BV BOUND x1239
 BV BOUND x1240
 BV BOUND x1241
 BV BOUND x1242
 BV BOUND x1243
 BV BOUND x1244
 BV BOUND x1245
 BV BOUND x1246
 BV BOUND x1247
 BV BOUND x1248
 BV BOUND x1249
 BV BOUND x1250
 BV BOUND x1251
 BV BOUND x1252
 BV BOUND x1253
 BV BOUND x1254
 BV BOUND x1255
 BV BOUND x1256
 BV BOUND x1257
 BV BOUND x1258
 BV BOUND x1259
 BV BOUND x1260
 BV BOUND x1261
 BV BOUND x1262
 BV BOUND x1263
 BV BOUND x1264
 BV BOUND x1265
 BV BOUND x1266
 BV BOUND x1267
 BV BOUND x1268
 BV BOUND x1269
 BV BOUND x1270
 BV BOUND x1271
 BV BOUND x1272
 BV BOUND x1273
 BV BOUND x1274
 BV BOUND x1275
 BV BOUND x1276
 BV BOUND x1277
 BV BOUND x1278
 BV BOUND x1279
 BV BOUND x1280
 BV BOUND x1281
 BV BOUND x1282
 BV BOUND x1283
 BV BOUND x1284
 BV BOUND x1285
 BV BOUND x1286
 BV BOUND x1287
 BV BOUND x1288
 BV BOUND x1289
 BV BOUND x1290
 BV BOUND x1291
 BV BOUND x1292
 BV BOUND x1293
 BV BOUND x1294
 BV BOUND x1295
 BV BOUND x1296
 BV BOUND x1297
 BV BOUND x1298
 BV BOUND x1299
 BV BOUND x1300
 BV BOUND x1301
 BV BOUND x1302
 BV BOUND x1303
 BV BOUND x1304
 BV BOUND x1305
 BV BOUND x1306
 BV BOUND x1307
 BV BOUND x1308
 BV BOUND x1309
 BV BOUND x1310
 BV BOUND x1311
 BV BOUND x1312
 BV BOUND x1313
 BV BOUND x1314
 BV BOUND x1315
 BV BOUND x1316
 BV BOUND x1317
 BV BOUND x1318
 BV BOUND x1319
 BV BOUND x1320
 BV BOUND x1321
 BV BOUND x1322
 BV BOUND x1323
 BV BOUND x1324
 BV BOUND x1325
 BV BOUND x1326
 BV BOUND x1327
 BV BOUND x1328
 BV BOUND x1329
 BV BOUND x1330
 BV BOUND x1331
 BV BOUND x1332
 BV BOUND x1333
 BV BOUND x1334
 BV BOUND x1335
 BV BOUND x1336
 BV BOUND x1337
 BV BOUND x1338
 BV BOUND x1339
 BV BOUND x1340
 BV BOUND x1341
 BV BOUND x1342
 BV BOUND x1343
 BV BOUND x1344
 BV BOUND x1345
 BV BOUND x1346
 BV BOUND x1347
 BV BOUND x1348
 BV BOUND x1349
 BV BOUND x1350
 BV BOUND x1351
 BV BOUND x1352
 BV BOUND x1353
 BV BOUND x1354
 BV BOUND x1355
 BV BOUND x1356
 BV BOUND x1357
 BV BOUND x1358
 BV BOUND x1359
 BV BOUND x1360
 BV BOUND x1361
 BV BOUND x1362
 BV BOUND x1363
 BV BOUND x1364
 BV BOUND x1365
 BV BOUND x1366
 BV BOUND x1367
 BV BOUND x1368
 BV BOUND x1369
 BV BOUND x1370
 BV BOUND x1371
 BV BOUND x1372
 BV BOUND x1373
 BV BOUND x1374
 BV BOUND x1375
 BV BOUND x1376
 BV BOUND x1377
 BV BOUND x1378
 BV BOUND x1379
 BV BOUND x1380
 BV BOUND x1381
 BV BOUND x1382
 BV BOUND x1383
 BV BOUND x1384
 BV BOUND x1385
 BV BOUND x1386
 BV BOUND x1387
 BV BOUND x1388
 BV BOUND x1389
 BV BOUND x1390
 BV BOUND x1391
 BV BOUND x1392
 BV BOUND x1393
 BV BOUND x1394
 BV BOUND x1395
 BV BOUND x1396
 BV BOUND x1397
 BV BOUND x1398
 BV BOUND x1399
 BV BOUND x1400
 BV BOUND x1401
 BV BOUND x1402
 BV BOUND x1403
 BV BOUND x1404
 BV BOUND x1405
 BV BOUND x1406
 BV BOUND x1407
 BV BOUND x1408
 BV BOUND x1409
 BV BOUND x1410
 BV BOUND x1411
 BV BOUND x1412
 BV BOUND x1413
 BV BOUND x1414
 BV BOUND x1415
 BV BOUND x1416
 BV BOUND x1417
 BV BOUND x1418
 BV BOUND x1419
 BV BOUND x1420
 BV BOUND x1421
 BV BOUND x1422
 BV BOUND x1423
 BV BOUND x1424
 BV BOUND x1425
 BV BOUND x1426
 BV BOUND x1427
 BV BOUND x1428
 BV BOUND x1429
 BV BOUND x1430
 BV BOUND x1431
 BV BOUND x1432
 BV BOUND x1433
 BV BOUND x1434
 BV BOUND x1435
 BV BOUND x1436
 BV BOUND x1437
 BV BOUND x1438
 BV BOUND x1439
 BV BOUND x1440
 BV BOUND x1441
 BV BOUND x1442
 BV BOUND x1443
 BV BOUND x1444
 BV BOUND x1445
 BV BOUND x1446
 BV BOUND x1447
 BV BOUND x1448
 BV BOUND x1449
 BV BOUND x1450
 BV BOUND x1451
 BV BOUND x1452
 BV BOUND x1453
 BV BOUND x1454
 BV BOUND x1455
 BV BOUND x1456
 BV BOUND x1457
 BV BOUND x1458
 BV BOUND x1459
 BV BOUND x1460
 BV BOUND x1461
 BV BOUND x1462
 BV BOUND x1463
 BV BOUND x1464
 BV BOUND x1465
 BV BOUND x1466
 BV BOUND x1467
 BV BOUND x1468
 BV BOUND x1469
 BV BOUND x1470
 BV BOUND x1471
 BV BOUND x1472
 BV BOUND x1473
 BV BOUND x1474
 BV BOUND x1475
 BV BOUND x1476
 BV BOUND x1477
 BV BOUND x1478
 BV BOUND x1479
 BV BOUND x1480
 BV BOUND x1481
 BV BOUND x1482
 BV BOUND x1483
 BV BOUND x1484
 BV BOUND x1485
 BV BOUND x1486
 BV BOUND x1487
 BV BOUND x1488
 BV BOUND x1489
 BV BOUND x1490
 BV BOUND x1491
 BV BOUND x1492
 BV BOUND x1493
 BV BOUND x1494
 BV BOUND x1495
 BV BOUND x1496
 BV BOUND x1497
 BV BOUND x1498
 BV BOUND x1499
 BV BOUND x1500
 BV BOUND x1501
 BV BOUND x1502
 BV BOUND x1503
 BV BOUND x1504
 BV BOUND x1505
 BV BOUND x1506
 BV BOUND x1507
 BV BOUND x1508
 BV BOUND x1509
 BV BOUND x1510
 BV BOUND x1511
 BV BOUND x1512
 BV BOUND x1513
 BV BOUND x1514
 BV BOUND x1515
 BV BOUND x1516
 BV BOUND x1517
 BV BOUND x1518
 BV BOUND x1519
 BV BOUND x1520
 BV BOUND x1521
 BV BOUND x1522
 BV BOUND x1523
 BV BOUND x1524
 BV BOUND x1525
 BV BOUND x1526
 BV BOUND x1527
 BV BOUND x1528
 BV BOUND x1529
 BV BOUND x1530
 BV BOUND x1531
 BV BOUND x1532
 BV BOUND x1533
 BV BOUND x1534
 BV BOUND x1535
 BV BOUND x1536
 BV BOUND x1537
 BV BOUND x1538
 BV BOUND x1539
 BV BOUND x1540
 BV BOUND x1541
 BV BOUND x1542
 BV BOUND x1543
 BV BOUND x1544
 BV BOUND x1545
 BV BOUND x1546
 BV BOUND x1547
 BV BOUND x1548
 BV BOUND x1549
 BV BOUND x1550
 BV BOUND x1551
 BV BOUND x1552
 BV BOUND x1553
 BV BOUND x1554
 BV BOUND x1555
 BV BOUND x1556
 BV BOUND x1557
 BV BOUND x1558
 BV BOUND x1559
 BV BOUND x1560
 BV BOUND x1561
 BV BOUND x1562
 BV BOUND x1563
 BV BOUND x1564
 BV BOUND x1565
 BV BOUND x1566
 BV BOUND x1567
 BV BOUND x1568
 BV BOUND x1569
 BV BOUND x1570
 BV BOUND x1571
 BV BOUND x1572
 BV BOUND x1573
 BV BOUND x1574
 BV BOUND x1575
 BV BOUND x1576
 BV BOUND x1577
 BV BOUND x1578
 BV BOUND x1579
 BV BOUND x1580
 BV BOUND x1581
 BV BOUND x1582
 BV BOUND x1583
 BV BOUND x1584
 BV BOUND x1585
 BV BOUND x1586
 BV BOUND x1587
 BV BOUND x1588
 BV BOUND x1589
 BV BOUND x1590
 BV BOUND x1591
 BV BOUND x1592
 BV BOUND x1593
 BV BOUND x1594
 BV BOUND x1595
 BV BOUND x1596
 BV BOUND x1597
 BV BOUND x1598
 BV BOUND x1599
 BV BOUND x1600
 BV BOUND x1601
 BV BOUND x1602
 BV BOUND x1603
 BV BOUND x1604
 BV BOUND x1605
 BV BOUND x1606
 BV BOUND x1607
 BV BOUND x1608
 BV BOUND x1609
 BV BOUND x1610
 BV BOUND x1611
 BV BOUND x1612
 BV BOUND x1613
 BV BOUND x1614
 BV BOUND x1615
 BV BOUND x1616
 BV BOUND x1617
 BV BOUND x1618
 BV BOUND x1619
 BV BOUND x1620
 BV BOUND x1621
 BV BOUND x1622
 BV BOUND x1623
 BV BOUND x1624
 BV BOUND x1625
 BV BOUND x1626
 BV BOUND x1627
 BV BOUND x1628
 BV BOUND x1629
 BV BOUND x1630
 BV BOUND x1631
 BV BOUND x1632
 BV BOUND x1633
 BV BOUND x1634
 BV BOUND x1635
 BV BOUND x1636
 BV BOUND x1637
 BV BOUND x1638
 BV BOUND x1639
 BV BOUND x1640
 BV BOUND x1641
 BV BOUND x1642
 BV BOUND x1643
 BV BOUND x1644
 BV BOUND x1645
 BV BOUND x1646
 BV BOUND x1647
 BV BOUND x1648
 BV BOUND x1649
 BV BOUND x1650
 BV BOUND x1651
 BV BOUND x1652
 BV BOUND x1653
 BV BOUND x1654
 BV BOUND x1655
 BV BOUND x1656
 BV BOUND x1657
 BV BOUND x1658
 BV BOUND x1659
 BV BOUND x1660
 BV BOUND x1661
 BV BOUND x1662
 BV BOUND x1663
 BV BOUND x1664
 BV BOUND x1665
 BV BOUND x1666
 BV BOUND x1667
 BV BOUND x1668
 BV BOUND x1669
 BV BOUND x1670
 BV BOUND x1671
 BV BOUND x1672
 BV BOUND x1673
 BV BOUND x1674
 BV BOUND x1675
 BV BOUND x1676
 BV BOUND x1677
 BV BOUND x1678
 BV BOUND x1679
 BV BOUND x1680
 BV BOUND x1681
 BV BOUND x1682
 BV BOUND x1683
 BV BOUND x1684
 BV BOUND x1685
 BV BOUND x1686
 BV BOUND x1687
 BV BOUND x1688
 BV BOUND x1689
 BV BOUND x1690
 BV BOUND x1691
 BV BOUND x1692
 BV BOUND x1693
 BV BOUND x1694
 BV BOUND x1695
 BV BOUND x1696
 BV BOUND x1697
 BV BOUND x1698
 BV BOUND x1699
 BV BOUND x1700
 BV BOUND x1701
 BV BOUND x1702
 BV BOUND x1703
 BV BOUND x1704
 BV BOUND x1705
 BV BOUND x1706
 BV BOUND x1707
 BV BOUND x1708
 BV BOUND x1709
 BV BOUND x1710
 BV BOUND x1711
 BV BOUND x1712
 BV BOUND x1713
 BV BOUND x1714
 BV BOUND x1715
 BV BOUND x1716
 BV BOUND x1717
 BV BOUND x1718
 BV BOUND x1719
 BV BOUND x1720
 BV BOUND x1721
 BV BOUND x1722
 BV BOUND x1723
 BV BOUND x1724
 BV BOUND x1725
 BV BOUND x1726
 BV BOUND x1727
 BV BOUND x1728
 BV BOUND x1729
 BV BOUND x1730
 BV BOUND x1731
 BV BOUND x1732
 BV BOUND x1733
 BV BOUND x1734
 BV BOUND x1735
 BV BOUND x1736
 BV BOUND x1737
 BV BOUND x1738
 BV BOUND x1739
 BV BOUND x1740
 BV BOUND x1741
 BV BOUND x1742
 BV BOUND x1743
 BV BOUND x1744
 BV BOUND x1745
 BV BOUND x1746
 BV BOUND x1747
 BV BOUND x1748
 BV BOUND x1749
 BV BOUND x1750
 BV BOUND x1751
 BV BOUND x1752
 BV BOUND x1753
 LO BOUND x1754 0
 UP BOUND x1754 1
 LO BOUND x1755 0
 UP BOUND x1755 1
 LO BOUND x1756 0
 UP BOUND x1756 1
 LO BOUND x1757 0
 UP BOUND x1757 1
 LO BOUND x1758 0
 UP BOUND x1758 1
 LO BOUND x1759 0
 UP BOUND x1759 1
 LO BOUND x1760 0
 UP BOUND x1760 1
 LO BOUND x1761 0
 UP BOUND x1761 1
 LO BOUND x1762 0
 UP BOUND x1762 1
 LO BOUND x1763 0
 UP BOUND x1763 1
 LO BOUND x1764 0
 UP BOUND x1764 1
 LO BOUND x1765 0
 UP BOUND x1765 1
 LO BOUND x1766 0
 UP BOUND x1766 1
 LO BOUND x1767 0
 UP BOUND x1767 1
 LO BOUND x1768 0
 UP BOUND x1768 1
 LO BOUND x1769 0
 UP BOUND x1769 1
 LO BOUND x1770 0
 UP BOUND x1770 1
 LO BOUND x1771 0
 UP BOUND x1771 1
 LO BOUND x1772 0
 UP BOUND x1772 1
 LO BOUND x1773 0
 UP BOUND x1773 1
 LO BOUND x1774 0
 UP BOUND x1774 1
 LO BOUND x1775 0
 UP BOUND x1775 1
 LO BOUND x1776 0
 UP BOUND x1776 1
 LO BOUND x1777 0
 UP BOUND x1777 1
 LO BOUND x1778 0
 UP BOUND x1778 1
 LO BOUND x1779 0
 UP BOUND x1779 1
 LO BOUND x1780 0
 UP BOUND x1780 1
 LO BOUND x1781 0
 UP BOUND x1781 1
 LO BOUND x1782 0
 UP BOUND x1782 1
 LO BOUND x1783 0
 UP BOUND x1783 1
 LO BOUND x1784 0
 UP BOUND x1784 1
 LO BOUND x1785 0
 UP BOUND x1785 1
 LO BOUND x1786 0
 UP BOUND x1786 1
 LO BOUND x1787 0
 UP BOUND x1787 1
 LO BOUND x1788 0
 UP BOUND x1788 1
 LO BOUND x1789 0
 UP BOUND x1789 1
 LO BOUND x1790 0
 UP BOUND x1790 1
 LO BOUND x1791 0
 UP BOUND x1791 1
 LO BOUND x1792 0
 UP BOUND x1792 1
 LO BOUND x1793 0
 UP BOUND x1793 1
 LO BOUND x1794 0
 UP BOUND x1794 1
 LO BOUND x1795 0
 UP BOUND x1795 1
 LO BOUND x1796 0
 UP BOUND x1796 1
 LO BOUND x1797 0
 UP BOUND x1797 1
 LO BOUND x1798 0
 UP BOUND x1798 1
 LO BOUND x1799 0
 UP BOUND x1799 1
 LO BOUND x1800 0
 UP BOUND x1800 1
 LO BOUND x1801 0
 UP BOUND x1801 1
 LO BOUND x1802 0
 UP BOUND x1802 1
 LO BOUND x1803 0
 UP BOUND x1803 1
 LO BOUND x1804 0
 UP BOUND x1804 1
 LO BOUND x1805 0
 UP BOUND x1805 1
 LO BOUND x1806 0
 UP BOUND x1806 1
 LO BOUND x1807 0
 UP BOUND x1807 1
 LO BOUND x1808 0
 UP BOUND x1808 1
 LO BOUND x1809 0
 UP BOUND x1809 1
 LO BOUND x1810 0
 UP BOUND x1810 1
 LO BOUND x1811 0
 UP BOUND x1811 1
 LO BOUND x1812 0
 UP BOUND x1812 1
 LO BOUND x1813 0
 UP BOUND x1813 1
 LO BOUND x1814 0
 UP BOUND x1814 1
 LO BOUND x1815 0
 UP BOUND x1815 1
 LO BOUND x1816 0
 UP BOUND x1816 1
 LO BOUND x1817 0
 UP BOUND x1817 1
 LO BOUND x1818 0
 UP BOUND x1818 1
 LO BOUND x1819 0
 UP BOUND x1819 1
 LO BOUND x1820 0
 UP BOUND x1820 1
 LO BOUND x1821 0
 UP BOUND x1821 1
 LO BOUND x1822 0
 UP BOUND x1822 1
 LO BOUND x1823 0
 UP BOUND x1823 1
 LO BOUND x1824 0
 UP BOUND x1824 1
 LO BOUND x1825 0
 UP BOUND x1825 1
 LO BOUND x1826 0
 UP BOUND x1826 1
 LO BOUND x1827 0
 UP BOUND x1827 1
 LO BOUND x1828 0
 UP BOUND x1828 1
 LO BOUND x1829 0
 UP BOUND x1829 1
 LO BOUND x1830 0
 UP BOUND x1830 1
 LO BOUND x1831 0
 UP BOUND x1831 1
 LO BOUND x1832 0
 UP BOUND x1832 1
 LO BOUND x1833 0
 UP BOUND x1833 1
 LO BOUND x1834 0
 UP BOUND x1834 1
 LO BOUND x1835 0
 UP BOUND x1835 1
 LO BOUND x1836 0
 UP BOUND x1836 1
 LO BOUND x1837 0
 UP BOUND x1837 1
 LO BOUND x1838 0
 UP BOUND x1838 1
 LO BOUND x1839 0
 UP BOUND x1839 1
 LO BOUND x1840 0
 UP BOUND x1840 1
 LO BOUND x1841 0
 UP BOUND x1841 1
 LO BOUND x1842 0
 UP BOUND x1842 1
 LO BOUND x1843 0
 UP BOUND x1843 1
 LO BOUND x1844 0
 UP BOUND x1844 1
 LO BOUND x1845 0
 UP BOUND x1845 1
 LO BOUND x1846 0
 UP BOUND x1846 1
 LO BOUND x1847 0
 UP BOUND x1847 1
 LO BOUND x1848 0
 UP BOUND x1848 1
 LO BOUND x1849 0
 UP BOUND x1849 1
 LO BOUND x1850 0
 UP BOUND x1850 1
 LO BOUND x1851 0
 UP BOUND x1851 1
 LO BOUND x1852 0
 UP BOUND x1852 1
 LO BOUND x1853 0
 UP BOUND x1853 1
 LO BOUND x1854 0
 UP BOUND x1854 1
 LO BOUND x1855 0
 UP BOUND x1855 1
 LO BOUND x1856 0
 UP BOUND x1856 1
 LO BOUND x1857 0
 UP BOUND x1857 1
 LO BOUND x1858 0
 UP BOUND x1858 1
 LO BOUND x1859 0
 UP BOUND x1859 1
 LO BOUND x1860 0
 UP BOUND x1860 1
 LO BOUND x1861 0
 UP BOUND x1861 1
 LO BOUND x1862 0
 UP BOUND x1862 1
 LO BOUND x1863 0
 UP BOUND x1863 1
 LO BOUND x1864 0
 UP BOUND x1864 1
 LO BOUND x1865 0
 UP BOUND x1865 1
 LO BOUND x1866 0
 UP BOUND x1866 1
 LO BOUND x1867 0
 UP BOUND x1867 1
 LO BOUND x1868 0
 UP BOUND x1868 1
 LO BOUND x1869 0
 UP BOUND x1869 1
 LO BOUND x1870 0
 UP BOUND x1870 1
 LO BOUND x1871 0
 UP BOUND x1871 1
 LO BOUND x1872 0
 UP BOUND x1872 1
 LO BOUND x1873 0
 UP BOUND x1873 1
 LO BOUND x1874 0
 UP BOUND x1874 1
 LO BOUND x1875 0
 UP BOUND x1875 1
 LO BOUND x1876 0
 UP BOUND x1876 1
 LO BOUND x1877 0
 UP BOUND x1877 1
 LO BOUND x1878 0
 UP BOUND x1878 1
 LO BOUND x1879 0
 UP BOUND x1879 1
 LO BOUND x1880 0
 UP BOUND x1880 1
 LO BOUND x1881 0
 UP BOUND x1881 1
 LO BOUND x1882 0
 UP BOUND x1882 1
 LO BOUND x1883 0
 UP BOUND x1883 1
 LO BOUND x1884 0
 UP BOUND x1884 1
 LO BOUND x1885 0
 UP BOUND x1885 1
 LO BOUND x1886 0
 UP BOUND x1886 1
 LO BOUND x1887 0
 UP BOUND x1887 1
 LO BOUND x1888 0
 UP BOUND x1888 1
 LO BOUND x1889 0
 UP BOUND x1889 1
 LO BOUND x1890 0
 UP BOUND x1890 1
 LO BOUND x1891 0
 UP BOUND x1891 1
 LO BOUND x1892 0
 UP BOUND x1892 1
 LO BOUND x1893 0
 UP BOUND x1893 1
 LO BOUND x1894 0
 UP BOUND x1894 1
 LO BOUND x1895 0
 UP BOUND x1895 1
 LO BOUND x1896 0
 UP BOUND x1896 1
 LO BOUND x1897 0
 UP BOUND x1897 1
 LO BOUND x1898 0
 UP BOUND x1898 1
 LO BOUND x1899 0
 UP BOUND x1899 1
 LO BOUND x1900 0
 UP BOUND x1900 1
 LO BOUND x1901 0
 UP BOUND x1901 1
 LO BOUND x1902 0
 UP BOUND x1902 1
 LO BOUND x1903 0
 UP BOUND x1903 1
 LO BOUND x1904 0
 UP BOUND x1904 1
 LO BOUND x1905 0
 UP BOUND x1905 1
 LO BOUND x1906 0
 UP BOUND x1906 1
 LO BOUND x1907 0
 UP BOUND x1907 1
 LO BOUND x1908 0
 UP BOUND x1908 1
 LO BOUND x1909 0
 UP BOUND x1909 1
 LO BOUND x1910 0
 UP BOUND x1910 1
 LO BOUND x1911 0
 UP BOUND x1911 1
 LO BOUND x1912 0
 UP BOUND x1912 1
 LO BOUND x1913 0
 UP BOUND x1913 1
 LO BOUND x1914 0
 UP BOUND x1914 1
 LO BOUND x1915 0
 UP BOUND x1915 1
 LO BOUND x1916 0
 UP BOUND x1916 1
 LO BOUND x1917 0
 UP BOUND x1917 1
 LO BOUND x1918 0
 UP BOUND x1918 1
 LO BOUND x1919 0
 UP BOUND x1919 1
 LO BOUND x1920 0
 UP BOUND x1920 1
 LO BOUND x1921 0
 UP BOUND x1921 1
 LO BOUND x1922 0
 UP BOUND x1922 1
 LO BOUND x1923 0
 UP BOUND x1923 1
 LO BOUND x1924 0
 UP BOUND x1924 1
 LO BOUND x1925 0
 UP BOUND x1925 1
 LO BOUND x1926 0
 UP BOUND x1926 1
 LO BOUND x1927 0
 UP BOUND x1927 1
 LO BOUND x1928 0
 UP BOUND x1928 1
 LO BOUND x1929 0
 UP BOUND x1929 1
 LO BOUND x1930 0
 UP BOUND x1930 1
 LO BOUND x1931 0
 UP BOUND x1931 1
 LO BOUND x1932 0
 UP BOUND x1932 1
 LO BOUND x1933 0
 UP BOUND x1933 1
 LO BOUND x1934 0
 UP BOUND x1934 1
 LO BOUND x1935 0
 UP BOUND x1935 1
 LO BOUND x1936 0
 UP BOUND x1936 1
 LO BOUND x1937 0
 UP BOUND x1937 1
 LO BOUND x1938 0
 UP BOUND x1938 1
 LO BOUND x1939 0
 UP BOUND x1939 1
 LO BOUND x1940 0
 UP BOUND x1940 1
 LO BOUND x1941 0
 UP BOUND x1941 1
 LO BOUND x1942 0
 UP BOUND x1942 1
 LO BOUND x1943 0
 UP BOUND x1943 1
 LO BOUND x1944 0
 UP BOUND x1944 1
 LO BOUND x1945 0
 UP BOUND x1945 1
 LO BOUND x1946 0
 UP BOUND x1946 1
 LO BOUND x1947 0
 UP BOUND x1947 1
 LO BOUND x1948 0
 UP BOUND x1948 1
 LO BOUND x1949 0
 UP BOUND x1949 1
 LO BOUND x1950 0
 UP BOUND x1950 1
 LO BOUND x1951 0
 UP BOUND x1951 1
 LO BOUND x1952 0
 UP BOUND x1952 1
 LO BOUND x1953 0
 UP BOUND x1953 1
 LO BOUND x1954 0
 UP BOUND x1954 1
 LO BOUND x1955 0
 UP BOUND x1955 1
 LO BOUND x1956 0
 UP BOUND x1956 1
 LO BOUND x1957 0
 UP BOUND x1957 1
 LO BOUND x1958 0
 UP BOUND x1958 1
 LO BOUND x1959 0
 UP BOUND x1959 1
 LO BOUND x1960 0
 UP BOUND x1960 1
 LO BOUND x1961 0
 UP BOUND x1961 1
 LO BOUND x1962 0
 UP BOUND x1962 1
 LO BOUND x1963 0
 UP BOUND x1963 1
 LO BOUND x1964 0
 UP BOUND x1964 1
 LO BOUND x1965 0
 UP BOUND x1965 1
 LO BOUND x1966 0
 UP BOUND x1966 1
 LO BOUND x1967 0
 UP BOUND x1967 1
 LO BOUND x1968 0
 UP BOUND x1968 1
 LO BOUND x1969 0
 UP BOUND x1969 1
 LO BOUND x1970 0
 UP BOUND x1970 1
 LO BOUND x1971 0
 UP BOUND x1971 1
 LO BOUND x1972 0
 UP BOUND x1972 1
 LO BOUND x1973 0
 UP BOUND x1973 1
 LO BOUND x1974 0
 UP BOUND x1974 1
 LO BOUND x1975 0
 UP BOUND x1975 1
 LO BOUND x1976 0
 UP BOUND x1976 1
 LO BOUND x1977 0
 UP BOUND x1977 1
 LO BOUND x1978 0
 UP BOUND x1978 1
 LO BOUND x1979 0
 UP BOUND x1979 1
 LO BOUND x1980 0
 UP BOUND x1980 1
 LO BOUND x1981 0
 UP BOUND x1981 1
 LO BOUND x1982 0
 UP BOUND x1982 1
 LO BOUND x1983 0
 UP BOUND x1983 1
 LO BOUND x1984 0
 UP BOUND x1984 1
 LO BOUND x1985 0
 UP BOUND x1985 1
 LO BOUND x1986 0
 UP BOUND x1986 1
 LO BOUND x1987 0
 UP BOUND x1987 1
 LO BOUND x1988 0
 UP BOUND x1988 1
 LO BOUND x1989 0
 UP BOUND x1989 1
 LO BOUND x1990 0
 UP BOUND x1990 1
 LO BOUND x1991 0
 UP BOUND x1991 1
 LO BOUND x1992 0
 UP BOUND x1992 1
 LO BOUND x1993 0
 UP BOUND x1993 1
 LO BOUND x1994 0
 UP BOUND x1994 1
 LO BOUND x1995 0
 UP BOUND x1995 1
 LO BOUND x1996 0
 UP BOUND x1996 1
 LO BOUND x1997 0
 UP BOUND x1997 1
 LO BOUND x1998 0
 UP BOUND x1998 1
 LO BOUND x1999 0
 UP BOUND x1999 1
 LO BOUND x2000 0
 UP BOUND x2000 1
 LO BOUND x2001 0
 UP BOUND x2001 1
 LO BOUND x2002 0
 UP BOUND x2002 1
 LO BOUND x2003 0
 UP BOUND x2003 1
 LO BOUND x2004 0
 UP BOUND x2004 1
 LO BOUND x2005 0
 UP BOUND x2005 1
 LO BOUND x2006 0
 UP BOUND x2006 1
 LO BOUND x2007 0
 UP BOUND x2007 1
 LO BOUND x2008 0
 UP BOUND x2008 1
 LO BOUND x2009 0
 UP BOUND x2009 1
 LO BOUND x2010 0
 UP BOUND x2010 1
 LO BOUND x2011 0
 UP BOUND x2011 1
 LO BOUND x2012 0
 UP BOUND x2012 1
 LO BOUND x2013 0
 UP BOUND x2013 1
 LO BOUND x2014 0
 UP BOUND x2014 1
 LO BOUND x2015 0
 UP BOUND x2015 1
 LO BOUND x2016 0
 UP BOUND x2016 1
 LO BOUND x2017 0
 UP BOUND x2017 1
 LO BOUND x2018 0
 UP BOUND x2018 1
 LO BOUND x2019 0
 UP BOUND x2019 1
 LO BOUND x2020 0
 UP BOUND x2020 1
 LO BOUND x2021 0
 UP BOUND x2021 1
 LO BOUND x2022 0
 UP BOUND x2022 1
 LO BOUND x2023 0
 UP BOUND x2023 1
 LO BOUND x2024 0
 UP BOUND x2024 1
 LO BOUND x2025 0
 UP BOUND x2025 1
 LO BOUND x2026 0
 UP BOUND x2026 1
 LO BOUND x2027 0
 UP BOUND x2027 1
 LO BOUND x2028 0
 UP BOUND x2028 1
 LO BOUND x2029 0
 UP BOUND x2029 1
 LO BOUND x2030 0
 UP BOUND x2030 1
 LO BOUND x2031 0
 UP BOUND x2031 1
 LO BOUND x2032 0
 UP BOUND x2032 1
 LO BOUND x2033 0
 UP BOUND x2033 1
 LO BOUND x2034 0
 UP BOUND x2034 1
 LO BOUND x2035 0
 UP BOUND x2035 1
 LO BOUND x2036 0
 UP BOUND x2036 1
 LO BOUND x2037 0
 UP BOUND x2037 1
 LO BOUND x2038 0
 UP BOUND x2038 1
 LO BOUND x2039 0
 UP BOUND x2039 1
 LO BOUND x2040 0
 UP BOUND x2040 1
 LO BOUND x2041 0
 UP BOUND x2041 1
 LO BOUND x2042 0
 UP BOUND x2042 1
 LO BOUND x2043 0
 UP BOUND x2043 1
 LO BOUND x2044 0
 UP BOUND x2044 1
 LO BOUND x2045 0
 UP BOUND x2045 1
 LO BOUND x2046 0
 UP BOUND x2046 1
 LO BOUND x2047 0
 UP BOUND x2047 1
 LO BOUND x2048 0
 UP BOUND x2048 1
 LO BOUND x2049 0
 UP BOUND x2049 1
 LO BOUND x2050 0
 UP BOUND x2050 1
 LO BOUND x2051 0
 UP BOUND x2051 1
 LO BOUND x2052 0
 UP BOUND x2052 1
 LO BOUND x2053 0
 UP BOUND x2053 1
 LO BOUND x2054 0
 UP BOUND x2054 1
 LO BOUND x2055 0
 UP BOUND x2055 1
 LO BOUND x2056 0
 UP BOUND x2056 1
 LO BOUND x2057 0
 UP BOUND x2057 1
 LO BOUND x2058 0
 UP BOUND x2058 1
 LO BOUND x2059 0
 UP BOUND x2059 1
 LO BOUND x2060 0
 UP BOUND x2060 1
 LO BOUND x2061 0
 UP BOUND x2061 1
 LO BOUND x2062 0
 UP BOUND x2062 1
 LO BOUND x2063 0
 UP BOUND x2063 1
 LO BOUND x2064 0
 UP BOUND x2064 1
 LO BOUND x2065 0
 UP BOUND x2065 1
 LO BOUND x2066 0
 UP BOUND x2066 1
 LO BOUND x2067 0
 UP BOUND x2067 1
 LO BOUND x2068 0
 UP BOUND x2068 1
 LO BOUND x2069 0
 UP BOUND x2069 1
 LO BOUND x2070 0
 UP BOUND x2070 1
 LO BOUND x2071 0
 UP BOUND x2071 1
 LO BOUND x2072 0
 UP BOUND x2072 1
 LO BOUND x2073 0
 UP BOUND x2073 1
 LO BOUND x2074 0
 UP BOUND x2074 1
 LO BOUND x2075 0
 UP BOUND x2075 1
 LO BOUND x2076 0
 UP BOUND x2076 1
 LO BOUND x2077 0
 UP BOUND x2077 1
 LO BOUND x2078 0
 UP BOUND x2078 1
 LO BOUND x2079 0
 UP BOUND x2079 1
 LO BOUND x2080 0
 UP BOUND x2080 1
 LO BOUND x2081 0
 UP BOUND x2081 1
 LO BOUND x2082 0
 UP BOUND x2082 1
 LO BOUND x2083 0
 UP BOUND x2083 1
 LO BOUND x2084 0
 UP BOUND x2084 1
 LO BOUND x2085 0
 UP BOUND x2085 1
 LO BOUND x2086 0
 UP BOUND x2086 1
 LO BOUND x2087 0
 UP BOUND x2087 1
 LO BOUND x2088 0
 UP BOUND x2088 1
 LO BOUND x2089 0
 UP BOUND x2089 1
 LO BOUND x2090 0
 UP BOUND x2090 1
 LO BOUND x2091 0
 UP BOUND x2091 1
 LO BOUND x2092 0
 UP BOUND x2092 1
 LO BOUND x2093 0
 UP BOUND x2093 1
 LO BOUND x2094 0
 UP BOUND x2094 1
 LO BOUND x2095 0
 UP BOUND x2095 1
 LO BOUND x2096 0
 UP BOUND x2096 1
 LO BOUND x2097 0
 UP BOUND x2097 1
 LO BOUND x2098 0
 UP BOUND x2098 1
 LO BOUND x2099 0
 UP BOUND x2099 1
 LO BOUND x2100 0
 UP BOUND x2100 1
 LO BOUND x2101 0
 UP BOUND x2101 1
 LO BOUND x2102 0
 UP BOUND x2102 1
 LO BOUND x2103 0
 UP BOUND x2103 1
 LO BOUND x2104 0
 UP BOUND x2104 1
 LO BOUND x2105 0
 UP BOUND x2105 1
 LO BOUND x2106 0
 UP BOUND x2106 1
 LO BOUND x2107 0
 UP BOUND x2107 1
 LO BOUND x2108 0
 UP BOUND x2108 1
 LO BOUND x2109 0
 UP BOUND x2109 1
 LO BOUND x2110 0
 UP BOUND x2110 1
 LO BOUND x2111 0
 UP BOUND x2111 1
 LO BOUND x2112 0
 UP BOUND x2112 1
 LO BOUND x2113 0
 UP BOUND x2113 1
 LO BOUND x2114 0
 UP BOUND x2114 1
 LO BOUND x2115 0
 UP BOUND x2115 1
 LO BOUND x2116 0
 UP BOUND x2116 1
 LO BOUND x2117 0
 UP BOUND x2117 1
 LO BOUND x2118 0
 UP BOUND x2118 1
 LO BOUND x2119 0
 UP BOUND x2119 1
 LO BOUND x2120 0
 UP BOUND x2120 1
 LO BOUND x2121 0
 UP BOUND x2121 1
 LO BOUND x2122 0
 UP BOUND x2122 1
 LO BOUND x2123 0
 UP BOUND x2123 1
 LO BOUND x2124 0
 UP BOUND x2124 1
 LO BOUND x2125 0
 UP BOUND x2125 1
 LO BOUND x2126 0
 UP BOUND x2126 1
 LO BOUND x2127 0
 UP BOUND x2127 1
 LO BOUND x2128 0
 UP BOUND x2128 1
 LO BOUND x2129 0
 UP BOUND x2129 1
 LO BOUND x2130 0
 UP BOUND x2130 1
 LO BOUND x2131 0
 UP BOUND x2131 1
 LO BOUND x2132 0
 UP BOUND x2132 1
 LO BOUND x2133 0
 UP BOUND x2133 1
 LO BOUND x2134 0
 UP BOUND x2134 1
 LO BOUND x2135 0
 UP BOUND x2135 1
 LO BOUND x2136 0
 UP BOUND x2136 1
 LO BOUND x2137 0
 UP BOUND x2137 1
 LO BOUND x2138 0
 UP BOUND x2138 1
 LO BOUND x2139 0
 UP BOUND x2139 1
 LO BOUND x2140 0
 UP BOUND x2140 1
 LO BOUND x2141 0
 UP BOUND x2141 1
 LO BOUND x2142 0
 UP BOUND x2142 1
 LO BOUND x2143 0
 UP BOUND x2143 1
 LO BOUND x2144 0
 UP BOUND x2144 1
 LO BOUND x2145 0
 UP BOUND x2145 1
 LO BOUND x2146 0
 UP BOUND x2146 1
 LO BOUND x2147 0
 UP BOUND x2147 1
 LO BOUND x2148 0
 UP BOUND x2148 1
 LO BOUND x2149 0
 UP BOUND x2149 1
 LO BOUND x2150 0
 UP BOUND x2150 1
 LO BOUND x2151 0
 UP BOUND x2151 1
 LO BOUND x2152 0
 UP BOUND x2152 1
 LO BOUND x2153 0
 UP BOUND x2153 1
 LO BOUND x2154 0
 UP BOUND x2154 1
 LO BOUND x2155 0
 UP BOUND x2155 1
 LO BOUND x2156 0
 UP BOUND x2156 1
 LO BOUND x2157 0
 UP BOUND x2157 1
 LO BOUND x2158 0
 UP BOUND x2158 1
 LO BOUND x2159 0
 UP BOUND x2159 1
 LO BOUND x2160 0
 UP BOUND x2160 1
 LO BOUND x2161 0
 UP BOUND x2161 1
 LO BOUND x2162 0
 UP BOUND x2162 1
 LO BOUND x2163 0
 UP BOUND x2163 1
 LO BOUND x2164 0
 UP BOUND x2164 1
 LO BOUND x2165 0
 UP BOUND x2165 1
 LO BOUND x2166 0
 UP BOUND x2166 1
 LO BOUND x2167 0
 UP BOUND x2167 1
 LO BOUND x2168 0
 UP BOUND x2168 1
 LO BOUND x2169 0
 UP BOUND x2169 1
 LO BOUND x2170 0
 UP BOUND x2170 1
 LO BOUND x2171 0
 UP BOUND x2171 1
 LO BOUND x2172 0
 UP BOUND x2172 1
 LO BOUND x2173 0
 UP BOUND x2173 1
 LO BOUND x2174 0
 UP BOUND x2174 1
 LO BOUND x2175 0
 UP BOUND x2175 1
 LO BOUND x2176 0
 UP BOUND x2176 1
 LO BOUND x2177 0
 UP BOUND x2177 1
 LO BOUND x2178 0
 UP BOUND x2178 1
 LO BOUND x2179 0
 UP BOUND x2179 1
 LO BOUND x2180 0
 UP BOUND x2180 1
 LO BOUND x2181 0
 UP BOUND x2181 1
 LO BOUND x2182 0
 UP BOUND x2182 1
 LO BOUND x2183 0
 UP BOUND x2183 1
 LO BOUND x2184 0
 UP BOUND x2184 1
 LO BOUND x2185 0
 UP BOUND x2185 1
 LO BOUND x2186 0
 UP BOUND x2186 1
 LO BOUND x2187 0
 UP BOUND x2187 1
 LO BOUND x2188 0
 UP BOUND x2188 1
 LO BOUND x2189 0
 UP BOUND x2189 1
 LO BOUND x2190 0
 UP BOUND x2190 1
 LO BOUND x2191 0
 UP BOUND x2191 1
 LO BOUND x2192 0
 UP BOUND x2192 1
 LO BOUND x2193 0
 UP BOUND x2193 1
 LO BOUND x2194 0
 UP BOUND x2194 1
 LO BOUND x2195 0
 UP BOUND x2195 1
 LO BOUND x2196 0
 UP BOUND x2196 1
 LO BOUND x2197 0
 UP BOUND x2197 1
 LO BOUND x2198 0
 UP BOUND x2198 1
 LO BOUND x2199 0
 UP BOUND x2199 1
 LO BOUND x2200 0
 UP BOUND x2200 1
 LO BOUND x2201 0
 UP BOUND x2201 1
 LO BOUND x2202 0
 UP BOUND x2202 1
 LO BOUND x2203 0
 UP BOUND x2203 1
 LO BOUND x2204 0
 UP BOUND x2204 1
 LO BOUND x2205 0
 UP BOUND x2205 1
 LO BOUND x2206 0
 UP BOUND x2206 1
 LO BOUND x2207 0
 UP BOUND x2207 1
 LO BOUND x2208 0
 UP BOUND x2208 1
 LO BOUND x2209 0
 UP BOUND x2209 1
 LO BOUND x2210 0
 UP BOUND x2210 1
 LO BOUND x2211 0
 UP BOUND x2211 1
 LO BOUND x2212 0
 UP BOUND x2212 1
 LO BOUND x2213 0
 UP BOUND x2213 1
 LO BOUND x2214 0
 UP BOUND x2214 1
 LO BOUND x2215 0
 UP BOUND x2215 1
 LO BOUND x2216 0
 UP BOUND x2216 1
 LO BOUND x2217 0
 UP BOUND x2217 1
 LO BOUND x2218 0
 UP BOUND x2218 1
 LO BOUND x2219 0
 UP BOUND x2219 1
 LO BOUND x2220 0
 UP BOUND x2220 1
 LO BOUND x2221 0
 UP BOUND x2221 1
 LO BOUND x2222 0
 UP BOUND x2222 1
 LO BOUND x2223 0
 UP BOUND x2223 1
 LO BOUND x2224 0
 UP BOUND x2224 1
 LO BOUND x2225 0
 UP BOUND x2225 1
 LO BOUND x2226 0
 UP BOUND x2226 1
 LO BOUND x2227 0
 UP BOUND x2227 1
 LO BOUND x2228 0
 UP BOUND x2228 1
 LO BOUND x2229 0
 UP BOUND x2229 1
 LO BOUND x2230 0
 UP BOUND x2230 1
 LO BOUND x2231 0
 UP BOUND x2231 1
 LO BOUND x2232 0
 UP BOUND x2232 1
 LO BOUND x2233 0
 UP BOUND x2233 1
 LO BOUND x2234 0
 UP BOUND x2234 1
 LO BOUND x2235 0
 UP BOUND x2235 1
 LO BOUND x2236 0
 UP BOUND x2236 1
 LO BOUND x2237 0
 UP BOUND x2237 1
 LO BOUND x2238 0
 UP BOUND x2238 1
 LO BOUND x2239 0
 UP BOUND x2239 1
 LO BOUND x2240 0
 UP BOUND x2240 1
 LO BOUND x2241 0
 UP BOUND x2241 1
 LO BOUND x2242 0
 UP BOUND x2242 1
 LO BOUND x2243 0
 UP BOUND x2243 1
 LO BOUND x2244 0
 UP BOUND x2244 1
 LO BOUND x2245 0
 UP BOUND x2245 1
 LO BOUND x2246 0
 UP BOUND x2246 1
 LO BOUND x2247 0
 UP BOUND x2247 1
 LO BOUND x2248 0
 UP BOUND x2248 1
 LO BOUND x2249 0
 UP BOUND x2249 1
 LO BOUND x2250 0
 UP BOUND x2250 1
 LO BOUND x2251 0
 UP BOUND x2251 1
 LO BOUND x2252 0
 UP BOUND x2252 1
 LO BOUND x2253 0
 UP BOUND x2253 1
 LO BOUND x2254 0
 UP BOUND x2254 1
 LO BOUND x2255 0
 UP BOUND x2255 1
 LO BOUND x2256 0
 UP BOUND x2256 1
 LO BOUND x2257 0
 UP BOUND x2257 1
 LO BOUND x2258 0
 UP BOUND x2258 1
 LO BOUND x2259 0
 UP BOUND x2259 1
 LO BOUND x2260 0
 UP BOUND x2260 1
 LO BOUND x2261 0
 UP BOUND x2261 1
 LO BOUND x2262 0
 UP BOUND x2262 1
 LO BOUND x2263 0
 UP BOUND x2263 1
 LO BOUND x2264 0
 UP BOUND x2264 1
 LO BOUND x2265 0
 UP BOUND x2265 1
 LO BOUND x2266 0
 UP BOUND x2266 1
 LO BOUND x2267 0
 UP BOUND x2267 1
 LO BOUND x2268 0
 UP BOUND x2268 1
 LO BOUND x2269 0
 UP BOUND x2269 1
 LO BOUND x2270 0
 UP BOUND x2270 1
 LO BOUND x2271 0
 UP BOUND x2271 1
 LO BOUND x2272 0
 UP BOUND x2272 1
 LO BOUND x2273 0
 UP BOUND x2273 1
 LO BOUND x2274 0
 UP BOUND x2274 1
 LO BOUND x2275 0
 UP BOUND x2275 1
 LO BOUND x2276 0
 UP BOUND x2276 1
 LO BOUND x2277 0
 UP BOUND x2277 1
 LO BOUND x2278 0
 UP BOUND x2278 1
 LO BOUND x2279 0
 UP BOUND x2279 1
 LO BOUND x2280 0
 UP BOUND x2280 1
 LO BOUND x2281 0
 UP BOUND x2281 1
 LO BOUND x2282 0
 UP BOUND x2282 1
 LO BOUND x2283 0
 UP BOUND x2283 1
 LO BOUND x2284 0
 UP BOUND x2284 1
 LO BOUND x2285 0
 UP BOUND x2285 1
 LO BOUND x2286 0
 UP BOUND x2286 1
 LO BOUND x2287 0
 UP BOUND x2287 1
 LO BOUND x2288 0
 UP BOUND x2288 1
 LO BOUND x2289 0
 UP BOUND x2289 1
 LO BOUND x2290 0
 UP BOUND x2290 1
 LO BOUND x2291 0
 UP BOUND x2291 1
 LO BOUND x2292 0
 UP BOUND x2292 1
 LO BOUND x2293 0
 UP BOUND x2293 1
 LO BOUND x2294 0
 UP BOUND x2294 1
 LO BOUND x2295 0
 UP BOUND x2295 1
 LO BOUND x2296 0
 UP BOUND x2296 1
 LO BOUND x2297 0
 UP BOUND x2297 1
 LO BOUND x2298 0
 UP BOUND x2298 1
 LO BOUND x2299 0
 UP BOUND x2299 1
 LO BOUND x2300 0
 UP BOUND x2300 1
 LO BOUND x2301 0
 UP BOUND x2301 1
 LO BOUND x2302 0
 UP BOUND x2302 1
 LO BOUND x2303 0
 UP BOUND x2303 1
 LO BOUND x2304 0
 UP BOUND x2304 1
 LO BOUND x2305 0
 UP BOUND x2305 1
 LO BOUND x2306 0
 UP BOUND x2306 1
 LO BOUND x2307 0
 UP BOUND x2307 1
 LO BOUND x2308 0
 UP BOUND x2308 1
 LO BOUND x2309 0
 UP BOUND x2309 1
 LO BOUND x2310 0
 UP BOUND x2310 1
 LO BOUND x2311 0
 UP BOUND x2311 1
 LO BOUND x2312 0
 UP BOUND x2312 1
 LO BOUND x2313 0
 UP BOUND x2313 1
 LO BOUND x2314 0
 UP BOUND x2314 1
 LO BOUND x2315 0
 UP BOUND x2315 1
 LO BOUND x2316 0
 UP BOUND x2316 1
 LO BOUND x2317 0
 UP BOUND x2317 1
 LO BOUND x2318 0
 UP BOUND x2318 1
 LO BOUND x2319 0
 UP BOUND x2319 1
 LO BOUND x2320 0
 UP BOUND x2320 1
 LO BOUND x2321 0
 UP BOUND x2321 1
 LO BOUND x2322 0
 UP BOUND x2322 1
 LO BOUND x2323 0
 UP BOUND x2323 1
 LO BOUND x2324 0
 UP BOUND x2324 1
 LO BOUND x2325 0
 UP BOUND x2325 1
 LO BOUND x2326 0
 UP BOUND x2326 1
 LO BOUND x2327 0
 UP BOUND x2327 1
 LO BOUND x2328 0
 UP BOUND x2328 1
 LO BOUND x2329 0
 UP BOUND x2329 1
 LO BOUND x2330 0
 UP BOUND x2330 1
 LO BOUND x2331 0
 UP BOUND x2331 1
 LO BOUND x2332 0
 UP BOUND x2332 1
 LO BOUND x2333 0
 UP BOUND x2333 1
 LO BOUND x2334 0
 UP BOUND x2334 1
 LO BOUND x2335 0
 UP BOUND x2335 1
 LO BOUND x2336 0
 UP BOUND x2336 1
 LO BOUND x2337 0
 UP BOUND x2337 1
 LO BOUND x2338 0
 UP BOUND x2338 1
 LO BOUND x2339 0
 UP BOUND x2339 1
 LO BOUND x2340 0
 UP BOUND x2340 1
 LO BOUND x2341 0
 UP BOUND x2341 1
 LO BOUND x2342 0
 UP BOUND x2342 1
 LO BOUND x2343 0
 UP BOUND x2343 1
 LO BOUND x2344 0
 UP BOUND x2344 1
 LO BOUND x2345 0
 UP BOUND x2345 1
 LO BOUND x2346 0
 UP BOUND x2346 1
 LO BOUND x2347 0
 UP BOUND x2347 1
 LO BOUND x2348 0
 UP BOUND x2348 1
 LO BOUND x2349 0
 UP BOUND x2349 1
 LO BOUND x2350 0
 UP BOUND x2350 1
 LO BOUND x2351 0
 UP BOUND x2351 1
 LO BOUND x2352 0
 UP BOUND x2352 1
 LO BOUND x2353 0
 UP BOUND x2353 1
 LO BOUND x2354 0
 UP BOUND x2354 1
 LO BOUND x2355 0
 UP BOUND x2355 1
 LO BOUND x2356 0
 UP BOUND x2356 1
 LO BOUND x2357 0
 UP BOUND x2357 1
 LO BOUND x2358 0
 UP BOUND x2358 1
 LO BOUND x2359 0
 UP BOUND x2359 1
 LO BOUND x2360 0
 UP BOUND x2360 1
 LO BOUND x2361 0
 UP BOUND x2361 1
 LO BOUND x2362 0
 UP BOUND x2362 1
 LO BOUND x2363 0
 UP BOUND x2363 1
 LO BOUND x2364 0
 UP BOUND x2364 1
 LO BOUND x2365 0
 UP BOUND x2365 1
 LO BOUND x2366 0
 UP BOUND x2366 1
 LO BOUND x2367 0
 UP BOUND x2367 1
 LO BOUND x2368 0
 UP BOUND x2368 1
 LO BOUND x2369 0
 UP BOUND x2369 1
 LO BOUND x2370 0
 UP BOUND x2370 1
 LO BOUND x2371 0
 UP BOUND x2371 1
 LO BOUND x2372 0
 UP BOUND x2372 1
 LO BOUND x2373 0
 UP BOUND x2373 1
 LO BOUND x2374 0
 UP BOUND x2374 1
 LO BOUND x2375 0
 UP BOUND x2375 1
 LO BOUND x2376 0
 UP BOUND x2376 1
 LO BOUND x2377 0
 UP BOUND x2377 1
 LO BOUND x2378 0
 UP BOUND x2378 1
 LO BOUND x2379 0
 UP BOUND x2379 1
 LO BOUND x2380 0
 UP BOUND x2380 1
 LO BOUND x2381 0
 UP BOUND x2381 1
 LO BOUND x2382 0
 UP BOUND x2382 1
 LO BOUND x2383 0
 UP BOUND x2383 1
 LO BOUND x2384 0
 UP BOUND x2384 1
 LO BOUND x2385 0
 UP BOUND x2385 1
 LO BOUND x2386 0
 UP BOUND x2386 1
 LO BOUND x2387 0
 UP BOUND x2387 1
 LO BOUND x2388 0
 UP BOUND x2388 1
 LO BOUND x2389 0
 UP BOUND x2389 1
 LO BOUND x2390 0
 UP BOUND x2390 1
 LO BOUND x2391 0
 UP BOUND x2391 1
 LO BOUND x2392 0
 UP BOUND x2392 1
 LO BOUND x2393 0
 UP BOUND x2393 1
 LO BOUND x2394 0
 UP BOUND x2394 1
 LO BOUND x2395 0
 UP BOUND x2395 1
 LO BOUND x2396 0
 UP BOUND x2396 1
 LO BOUND x2397 0
 UP BOUND x2397 1
 LO BOUND x2398 0
 UP BOUND x2398 1
 LO BOUND x2399 0
 UP BOUND x2399 1
 LO BOUND x2400 0
 UP BOUND x2400 1
 LO BOUND x2401 0
 UP BOUND x2401 1
 LO BOUND x2402 0
 UP BOUND x2402 1
 LO BOUND x2403 0
 UP BOUND x2403 1
 LO BOUND x2404 0
 UP BOUND x2404 1
 LO BOUND x2405 0
 UP BOUND x2405 1
 LO BOUND x2406 0
 UP BOUND x2406 1
 LO BOUND x2407 0
 UP BOUND x2407 1
 LO BOUND x2408 0
 UP BOUND x2408 1
 LO BOUND x2409 0
 UP BOUND x2409 1
 LO BOUND x2410 0
 UP BOUND x2410 1
 LO BOUND x2411 0
 UP BOUND x2411 1
 LO BOUND x2412 0
 UP BOUND x2412 1
 LO BOUND x2413 0
 UP BOUND x2413 1
 LO BOUND x2414 0
 UP BOUND x2414 1
 LO BOUND x2415 0
 UP BOUND x2415 1
 LO BOUND x2416 0
 UP BOUND x2416 1
 LO BOUND x2417 0
 UP BOUND x2417 1
 LO BOUND x2418 0
 UP BOUND x2418 1
 LO BOUND x2419 0
 UP BOUND x2419 1
 LO BOUND x2420 0
 UP BOUND x2420 1
 LO BOUND x2421 0
 UP BOUND x2421 1
 LO BOUND x2422 0
 UP BOUND x2422 1
 LO BOUND x2423 0
 UP BOUND x2423 1
 LO BOUND x2424 0
 UP BOUND x2424 1
 LO BOUND x2425 0
 UP BOUND x2425 1
 LO BOUND x2426 0
 UP BOUND x2426 1
 LO BOUND x2427 0
 UP BOUND x2427 1
 LO BOUND x2428 0
 UP BOUND x2428 1
 LO BOUND x2429 0
 UP BOUND x2429 1
 LO BOUND x2430 0
 UP BOUND x2430 1
 LO BOUND x2431 0
 UP BOUND x2431 1
 LO BOUND x2432 0
 UP BOUND x2432 1
 LO BOUND x2433 0
 UP BOUND x2433 1
 LO BOUND x2434 0
 UP BOUND x2434 1
 LO BOUND x2435 0
 UP BOUND x2435 1
 LO BOUND x2436 0
 UP BOUND x2436 1
 LO BOUND x2437 0
 UP BOUND x2437 1
 LO BOUND x2438 0
 UP BOUND x2438 1
 LO BOUND x2439 0
 UP BOUND x2439 1
 LO BOUND x2440 0
 UP BOUND x2440 1
 LO BOUND x2441 0
 UP BOUND x2441 1
 LO BOUND x2442 0
 UP BOUND x2442 1
 LO BOUND x2443 0
 UP BOUND x2443 1
 LO BOUND x2444 0
 UP BOUND x2444 1
 LO BOUND x2445 0
 UP BOUND x2445 1
 LO BOUND x2446 0
 UP BOUND x2446 1
 LO BOUND x2447 0
 UP BOUND x2447 1
 LO BOUND x2448 0
 UP BOUND x2448 1
 LO BOUND x2449 0
 UP BOUND x2449 1
 LO BOUND x2450 0
 UP BOUND x2450 1
 LO BOUND x2451 0
 UP BOUND x2451 1
 LO BOUND x2452 0
 UP BOUND x2452 1
 LO BOUND x2453 0
 UP BOUND x2453 1
 LO BOUND x2454 0
 UP BOUND x2454 1
 LO BOUND x2455 0
 UP BOUND x2455 1
 LO BOUND x2456 0
 UP BOUND x2456 1
 LO BOUND x2457 0
 UP BOUND x2457 1
 LO BOUND x2458 0
 UP BOUND x2458 1
 LO BOUND x2459 0
 UP BOUND x2459 1
 LO BOUND x2460 0
 UP BOUND x2460 1
 LO BOUND x2461 0
 UP BOUND x2461 1
 LO BOUND x2462 0
 UP BOUND x2462 1
 LO BOUND x2463 0
 UP BOUND x2463 1
 LO BOUND x2464 0
 UP BOUND x2464 1
 LO BOUND x2465 0
 UP BOUND x2465 1
 LO BOUND x2466 0
 UP BOUND x2466 1
 LO BOUND x2467 0
 UP BOUND x2467 1
 LO BOUND x2468 0
 UP BOUND x2468 1
 LO BOUND x2469 0
 UP BOUND x2469 1
 LO BOUND x2470 0
 UP BOUND x2470 1
 LO BOUND x2471 0
 UP BOUND x2471 1
 LO BOUND x2472 0
 UP BOUND x2472 1
 LO BOUND x2473 0
 UP BOUND x2473 1
 LO BOUND x2474 0
 UP BOUND x2474 1
 LO BOUND x2475 0
 UP BOUND x2475 1
 LO BOUND x2476 0
 UP BOUND x2476 1
 LO BOUND x2477 0
 UP BOUND x2477 1
 LO BOUND x2478 0
 UP BOUND x2478 1
 LO BOUND x2479 0
 UP BOUND x2479 1
 LO BOUND x2480 0
 UP BOUND x2480 1
 LO BOUND x2481 0
 UP BOUND x2481 1
 LO BOUND x2482 0
 UP BOUND x2482 1
 LO BOUND x2483 0
 UP BOUND x2483 1
 LO BOUND x2484 0
 UP BOUND x2484 1
 LO BOUND x2485 0
 UP BOUND x2485 1
 LO BOUND x2486 0
 UP BOUND x2486 1
 LO BOUND x2487 0
 UP BOUND x2487 1
 LO BOUND x2488 0
 UP BOUND x2488 1
 LO BOUND x2489 0
 UP BOUND x2489 1
 LO BOUND x2490 0
 UP BOUND x2490 1
 LO BOUND x2491 0
 UP BOUND x2491 1
 LO BOUND x2492 0
 UP BOUND x2492 1
 LO BOUND x2493 0
 UP BOUND x2493 1
 LO BOUND x2494 0
 UP BOUND x2494 1
 LO BOUND x2495 0
 UP BOUND x2495 1
 LO BOUND x2496 0
 UP BOUND x2496 1
 LO BOUND x2497 0
 UP BOUND x2497 1
 LO BOUND x2498 0
 UP BOUND x2498 1
 LO BOUND x2499 0
 UP BOUND x2499 1
 LO BOUND x2500 0
 UP BOUND x2500 1
 LO BOUND x2501 0
 UP BOUND x2501 1
 LO BOUND x2502 0
 UP BOUND x2502 1
 LO BOUND x2503 0
 UP BOUND x2503 1
 LO BOUND x2504 0
 UP BOUND x2504 1
 LO BOUND x2505 0
 UP BOUND x2505 1
 LO BOUND x2506 0
 UP BOUND x2506 1
 LO BOUND x2507 0
 UP BOUND x2507 1
 LO BOUND x2508 0
 UP BOUND x2508 1
 LO BOUND x2509 0
 UP BOUND x2509 1
 LO BOUND x2510 0
 UP BOUND x2510 1
 LO BOUND x2511 0
 UP BOUND x2511 1
 LO BOUND x2512 0
 UP BOUND x2512 1
 LO BOUND x2513 0
 UP BOUND x2513 1
 LO BOUND x2514 0
 UP BOUND x2514 1
 LO BOUND x2515 0
 UP BOUND x2515 1
 LO BOUND x2516 0
 UP BOUND x2516 1
 LO BOUND x2517 0
 UP BOUND x2517 1
 LO BOUND x2518 0
 UP BOUND x2518 1
 LO BOUND x2519 0
 UP BOUND x2519 1
 LO BOUND x2520 0
 UP BOUND x2520 1
 LO BOUND x2521 0
 UP BOUND x2521 1
 LO BOUND x2522 0
 UP BOUND x2522 1
 LO BOUND x2523 0
 UP BOUND x2523 1
 LO BOUND x2524 0
 UP BOUND x2524 1
 LO BOUND x2525 0
 UP BOUND x2525 1
 LO BOUND x2526 0
 UP BOUND x2526 1
 LO BOUND x2527 0
 UP BOUND x2527 1
 LO BOUND x2528 0
 UP BOUND x2528 1
 LO BOUND x2529 0
 UP BOUND x2529 1
 LO BOUND x2530 0
 UP BOUND x2530 1
 LO BOUND x2531 0
 UP BOUND x2531 1
 LO BOUND x2532 0
 UP BOUND x2532 1
 LO BOUND x2533 0
 UP BOUND x2533 1
 LO BOUND x2534 0
 UP BOUND x2534 1
 LO BOUND x2535 0
 UP BOUND x2535 1
 LO BOUND x2536 0
 UP BOUND x2536 1
 LO BOUND x2537 0
 UP BOUND x2537 1
 LO BOUND x2538 0
 UP BOUND x2538 1
 LO BOUND x2539 0
 UP BOUND x2539 1
 LO BOUND x2540 0
 UP BOUND x2540 1
 LO BOUND x2541 0
 UP BOUND x2541 1
 LO BOUND x2542 0
 UP BOUND x2542 1
 LO BOUND x2543 0
 UP BOUND x2543 1
 LO BOUND x2544 0
 UP BOUND x2544 1
 LO BOUND x2545 0
 UP BOUND x2545 1
 LO BOUND x2546 0
 UP BOUND x2546 1
 LO BOUND x2547 0
 UP BOUND x2547 1
 LO BOUND x2548 0
 UP BOUND x2548 1
 LO BOUND x2549 0
 UP BOUND x2549 1
 LO BOUND x2550 0
 UP BOUND x2550 1
 LO BOUND x2551 0
 UP BOUND x2551 1
 LO BOUND x2552 0
 UP BOUND x2552 1
 LO BOUND x2553 0
 UP BOUND x2553 1
 LO BOUND x2554 0
 UP BOUND x2554 1
 LO BOUND x2555 0
 UP BOUND x2555 1
 LO BOUND x2556 0
 UP BOUND x2556 1
 LO BOUND x2557 0
 UP BOUND x2557 1
 LO BOUND x2558 0
 UP BOUND x2558 1
 LO BOUND x2559 0
 UP BOUND x2559 1
 LO BOUND x2560 0
 UP BOUND x2560 1
 LO BOUND x2561 0
 UP BOUND x2561 1
 LO BOUND x2562 0
 UP BOUND x2562 1
 LO BOUND x2563 0
 UP BOUND x2563 1
 LO BOUND x2564 0
 UP BOUND x2564 1
 LO BOUND x2565 0
 UP BOUND x2565 1
 LO BOUND x2566 0
 UP BOUND x2566 1
 LO BOUND x2567 0
 UP BOUND x2567 1
 LO BOUND x2568 0
 UP BOUND x2568 1
 LO BOUND x2569 0
 UP BOUND x2569 1
 LO BOUND x2570 0
 UP BOUND x2570 1
 LO BOUND x2571 0
 UP BOUND x2571 1
 LO BOUND x2572 0
 UP BOUND x2572 1
 LO BOUND x2573 0
 UP BOUND x2573 1
 LO BOUND x2574 0
 UP BOUND x2574 1
 LO BOUND x2575 0
 UP BOUND x2575 1
 LO BOUND x2576 0
 UP BOUND x2576 1
 LO BOUND x2577 0
 UP BOUND x2577 1
 LO BOUND x2578 0
 UP BOUND x2578 1
 LO BOUND x2579 0
 UP BOUND x2579 1
 LO BOUND x2580 0
 UP BOUND x2580 1
 LO BOUND x2581 0
 UP BOUND x2581 1
 LO BOUND x2582 0
 UP BOUND x2582 1
 LO BOUND x2583 0
 UP BOUND x2583 1
 LO BOUND x2584 0
 UP BOUND x2584 1
 LO BOUND x2585 0
 UP BOUND x2585 1
 LO BOUND x2586 0
 UP BOUND x2586 1
 LO BOUND x2587 0
 UP BOUND x2587 1
 LO BOUND x2588 0
 UP BOUND x2588 1
 LO BOUND x2589 0
 UP BOUND x2589 1
 LO BOUND x2590 0
 UP BOUND x2590 1
 LO BOUND x2591 0
 UP BOUND x2591 1
 LO BOUND x2592 0
 UP BOUND x2592 1
 LO BOUND x2593 0
 UP BOUND x2593 1
 LO BOUND x2594 0
 UP BOUND x2594 1
 LO BOUND x2595 0
 UP BOUND x2595 1
 LO BOUND x2596 0
 UP BOUND x2596 1
 LO BOUND x2597 0
 UP BOUND x2597 1
 LO BOUND x2598 0
 UP BOUND x2598 1
 LO BOUND x2599 0
 UP BOUND x2599 1
 LO BOUND x2600 0
 UP BOUND x2600 1
 LO BOUND x2601 0
 UP BOUND x2601 1
 LO BOUND x2602 0
 UP BOUND x2602 1
 LO BOUND x2603 0
 UP BOUND x2603 1
 LO BOUND x2604 0
 UP BOUND x2604 1
 LO BOUND x2605 0
 UP BOUND x2605 1
 LO BOUND x2606 0
 UP BOUND x2606 1
 LO BOUND x2607 0
 UP BOUND x2607 1
 LO BOUND x2608 0
 UP BOUND x2608 1
 LO BOUND x2609 0
 UP BOUND x2609 1
 LO BOUND x2610 0
 UP BOUND x2610 1
 LO BOUND x2611 0
 UP BOUND x2611 1
 LO BOUND x2612 0
 UP BOUND x2612 1
 LO BOUND x2613 0
 UP BOUND x2613 1
 LO BOUND x2614 0
 UP BOUND x2614 1
 LO BOUND x2615 0
 UP BOUND x2615 1
 LO BOUND x2616 0
 UP BOUND x2616 1
 LO BOUND x2617 0
 UP BOUND x2617 1
 LO BOUND x2618 0
 UP BOUND x2618 1
 LO BOUND x2619 0
 UP BOUND x2619 1
 LO BOUND x2620 0
 UP BOUND x2620 1
 LO BOUND x2621 0
 UP BOUND x2621 1
 LO BOUND x2622 0
 UP BOUND x2622 1
 LO BOUND x2623 0
 UP BOUND x2623 1
 LO BOUND x2624 0
 UP BOUND x2624 1
 LO BOUND x2625 0
 UP BOUND x2625 1
 LO BOUND x2626 0
 UP BOUND x2626 1
 LO BOUND x2627 0
 UP BOUND x2627 1
 LO BOUND x2628 0
 UP BOUND x2628 1
 LO BOUND x2629 0
 UP BOUND x2629 1
 LO BOUND x2630 0
 UP BOUND x2630 1
 LO BOUND x2631 0
 UP BOUND x2631 1
 LO BOUND x2632 0
 UP BOUND x2632 1
 LO BOUND x2633 0
 UP BOUND x2633 1
 LO BOUND x2634 0
 UP BOUND x2634 1
 LO BOUND x2635 0
 UP BOUND x2635 1
 LO BOUND x2636 0
 UP BOUND x2636 1
 LO BOUND x2637 0
 UP BOUND x2637 1
 LO BOUND x2638 0
 UP BOUND x2638 1
 LO BOUND x2639 0
 UP BOUND x2639 1
 LO BOUND x2640 0
 UP BOUND x2640 1
 LO BOUND x2641 0
 UP BOUND x2641 1
 LO BOUND x2642 0
 UP BOUND x2642 1
 LO BOUND x2643 0
 UP BOUND x2643 1
 LO BOUND x2644 0
 UP BOUND x2644 1
 LO BOUND x2645 0
 UP BOUND x2645 1
 LO BOUND x2646 0
 UP BOUND x2646 1
 LO BOUND x2647 0
 UP BOUND x2647 1
 LO BOUND x2648 0
 UP BOUND x2648 1
 LO BOUND x2649 0
 UP BOUND x2649 1
 LO BOUND x2650 0
 UP BOUND x2650 1
 LO BOUND x2651 0
 UP BOUND x2651 1
 LO BOUND x2652 0
 UP BOUND x2652 1
 LO BOUND x2653 0
 UP BOUND x2653 1
 LO BOUND x2654 0
 UP BOUND x2654 1
 LO BOUND x2655 0
 UP BOUND x2655 1
 LO BOUND x2656 0
 UP BOUND x2656 1
 LO BOUND x2657 0
 UP BOUND x2657 1
 LO BOUND x2658 0
 UP BOUND x2658 1
 LO BOUND x2659 0
 UP BOUND x2659 1
 LO BOUND x2660 0
 UP BOUND x2660 1
 LO BOUND x2661 0
 UP BOUND x2661 1
 LO BOUND x2662 0
 UP BOUND x2662 1
 LO BOUND x2663 0
 UP BOUND x2663 1
 LO BOUND x2664 0
 UP BOUND x2664 1
 LO BOUND x2665 0
 UP BOUND x2665 1
 LO BOUND x2666 0
 UP BOUND x2666 1
 LO BOUND x2667 0
 UP BOUND x2667 1
 LO BOUND x2668 0
 UP BOUND x2668 1
 LO BOUND x2669 0
 UP BOUND x2669 1
 LO BOUND x2670 0
 UP BOUND x2670 1
 LO BOUND x2671 0
 UP BOUND x2671 1
 LO BOUND x2672 0
 UP BOUND x2672 1
 LO BOUND x2673 0
 UP BOUND x2673 1
 LO BOUND x2674 0
 UP BOUND x2674 1
 LO BOUND x2675 0
 UP BOUND x2675 1
 LO BOUND x2676 0
 UP BOUND x2676 1
 LO BOUND x2677 0
 UP BOUND x2677 1
 LO BOUND x2678 0
 UP BOUND x2678 1
 LO BOUND x2679 0
 UP BOUND x2679 1
 LO BOUND x2680 0
 UP BOUND x2680 1
 LO BOUND x2681 0
 UP BOUND x2681 1
 LO BOUND x2682 0
 UP BOUND x2682 1
 LO BOUND x2683 0
 UP BOUND x2683 1
 LO BOUND x2684 0
 UP BOUND x2684 1
 LO BOUND x2685 0
 UP BOUND x2685 1
 LO BOUND x2686 0
 UP BOUND x2686 1
 LO BOUND x2687 0
 UP BOUND x2687 1
 LO BOUND x2688 0
 UP BOUND x2688 1
 LO BOUND x2689 0
 UP BOUND x2689 1
 LO BOUND x2690 0
 UP BOUND x2690 1
 LO BOUND x2691 0
 UP BOUND x2691 1
 LO BOUND x2692 0
 UP BOUND x2692 1
 LO BOUND x2693 0
 UP BOUND x2693 1
 LO BOUND x2694 0
 UP BOUND x2694 1
 LO BOUND x2695 0
 UP BOUND x2695 1
 LO BOUND x2696 0
 UP BOUND x2696 1
 LO BOUND x2697 0
 UP BOUND x2697 1
 LO BOUND x2698 0
 UP BOUND x2698 1
 LO BOUND x2699 0
 UP BOUND x2699 1
 LO BOUND x2700 0
 UP BOUND x2700 1
 LO BOUND x2701 0
 UP BOUND x2701 1
 LO BOUND x2702 0
 UP BOUND x2702 1
 LO BOUND x2703 0
 UP BOUND x2703 1
 LO BOUND x2704 0
 UP BOUND x2704 1
 LO BOUND x2705 0
 UP BOUND x2705 1
 LO BOUND x2706 0
 UP BOUND x2706 1
 LO BOUND x2707 0
 UP BOUND x2707 1
 LO BOUND x2708 0
 UP BOUND x2708 1
 LO BOUND x2709 0
 UP BOUND x2709 1
 LO BOUND x2710 0
 UP BOUND x2710 1
 LO BOUND x2711 0
 UP BOUND x2711 1
 LO BOUND x2712 0
 UP BOUND x2712 1
 LO BOUND x2713 0
 UP BOUND x2713 1
 LO BOUND x2714 0
 UP BOUND x2714 1
 LO BOUND x2715 0
 UP BOUND x2715 1
 LO BOUND x2716 0
 UP BOUND x2716 1
 LO BOUND x2717 0
 UP BOUND x2717 1
 LO BOUND x2718 0
 UP BOUND x2718 1
 LO BOUND x2719 0
 UP BOUND x2719 1
 LO BOUND x2720 0
 UP BOUND x2720 1
 LO BOUND x2721 0
 UP BOUND x2721 1
 LO BOUND x2722 0
 UP BOUND x2722 1
 LO BOUND x2723 0
 UP BOUND x2723 1
 LO BOUND x2724 0
 UP BOUND x2724 1
 LO BOUND x2725 0
 UP BOUND x2725 1
 LO BOUND x2726 0
 UP BOUND x2726 1
 LO BOUND x2727 0
 UP BOUND x2727 1
 LO BOUND x2728 0
 UP BOUND x2728 1
 LO BOUND x2729 0
 UP BOUND x2729 1
 LO BOUND x2730 0
 UP BOUND x2730 1
 LO BOUND x2731 0
 UP BOUND x2731 1
 LO BOUND x2732 0
 UP BOUND x2732 1
 LO BOUND x2733 0
 UP BOUND x2733 1
 LO BOUND x2734 0
 UP BOUND x2734 1
 LO BOUND x2735 0
 UP BOUND x2735 1
 LO BOUND x2736 0
 UP BOUND x2736 1
 LO BOUND x2737 0
 UP BOUND x2737 1
 LO BOUND x2738 0
 UP BOUND x2738 1
 LO BOUND x2739 0
 UP BOUND x2739 1
 LO BOUND x2740 0
 UP BOUND x2740 1
 LO BOUND x2741 0
 UP BOUND x2741 1
 LO BOUND x2742 0
 UP BOUND x2742 1
 LO BOUND x2743 0
 UP BOUND x2743 1
 LO BOUND x2744 0
 UP BOUND x2744 1
 LO BOUND x2745 0
 UP BOUND x2745 1
 LO BOUND x2746 0
 UP BOUND x2746 1
 LO BOUND x2747 0
 UP BOUND x2747 1
 LO BOUND x2748 0
 UP BOUND x2748 1
 LO BOUND x2749 0
 UP BOUND x2749 1
 LO BOUND x2750 0
 UP BOUND x2750 1
 LO BOUND x2751 0
 UP BOUND x2751 1
 LO BOUND x2752 0
 UP BOUND x2752 1
 LO BOUND x2753 0
 UP BOUND x2753 1
 LO BOUND x2754 0
 UP BOUND x2754 1
 LO BOUND x2755 0
 UP BOUND x2755 1
 LO BOUND x2756 0
 UP BOUND x2756 1
 LO BOUND x2757 0
 UP BOUND x2757 1
 LO BOUND x2758 0
 UP BOUND x2758 1
 LO BOUND x2759 0
 UP BOUND x2759 1
 LO BOUND x2760 0
 UP BOUND x2760 1
 LO BOUND x2761 0
 UP BOUND x2761 1
 LO BOUND x2762 0
 UP BOUND x2762 1
 LO BOUND x2763 0
 UP BOUND x2763 1
 LO BOUND x2764 0
 UP BOUND x2764 1
 LO BOUND x2765 0
 UP BOUND x2765 1
 LO BOUND x2766 0
 UP BOUND x2766 1
 LO BOUND x2767 0
 UP BOUND x2767 1
 LO BOUND x2768 0
 UP BOUND x2768 1
 LO BOUND x2769 0
 UP BOUND x2769 1
 LO BOUND x2770 0
 UP BOUND x2770 1
 LO BOUND x2771 0
 UP BOUND x2771 1
 LO BOUND x2772 0
 UP BOUND x2772 1
 LO BOUND x2773 0
 UP BOUND x2773 1
 LO BOUND x2774 0
 UP BOUND x2774 1
 LO BOUND x2775 0
 UP BOUND x2775 1
 LO BOUND x2776 0
 UP BOUND x2776 1
 LO BOUND x2777 0
 UP BOUND x2777 1
 LO BOUND x2778 0
 UP BOUND x2778 1
 LO BOUND x2779 0
 UP BOUND x2779 1
 LO BOUND x2780 0
 UP BOUND x2780 1
 LO BOUND x2781 0
 UP BOUND x2781 1
 LO BOUND x2782 0
 UP BOUND x2782 1
 LO BOUND x2783 0
 UP BOUND x2783 1
 LO BOUND x2784 0
 UP BOUND x2784 1
 LO BOUND x2785 0
 UP BOUND x2785 1
 LO BOUND x2786 0
 UP BOUND x2786 1
 LO BOUND x2787 0
 UP BOUND x2787 1
 LO BOUND x2788 0
 UP BOUND x2788 1
 LO BOUND x2789 0
 UP BOUND x2789 1
 LO BOUND x2790 0
 UP BOUND x2790 1
 LO BOUND x2791 0
 UP BOUND x2791 1
 LO BOUND x2792 0
 UP BOUND x2792 1
 LO BOUND x2793 0
 UP BOUND x2793 1
 LO BOUND x2794 0
 UP BOUND x2794 1
 LO BOUND x2795 0
 UP BOUND x2795 1
 LO BOUND x2796 0
 UP BOUND x2796 1
 LO BOUND x2797 0
 UP BOUND x2797 1
 LO BOUND x2798 0
 UP BOUND x2798 1
 LO BOUND x2799 0
 UP BOUND x2799 1
 LO BOUND x2800 0
 UP BOUND x2800 1
 LO BOUND x2801 0
 UP BOUND x2801 1
 LO BOUND x2802 0
 UP BOUND x2802 1
 LO BOUND x2803 0
 UP BOUND x2803 1
 LO BOUND x2804 0
 UP BOUND x2804 1
 LO BOUND x2805 0
 UP BOUND x2805 1
 LO BOUND x2806 0
 UP BOUND x2806 1
 LO BOUND x2807 0
 UP BOUND x2807 1
 LO BOUND x2808 0
 UP BOUND x2808 1
 LO BOUND x2809 0
 UP BOUND x2809 1
 LO BOUND x2810 0
 UP BOUND x2810 1
 LO BOUND x2811 0
 UP BOUND x2811 1
 LO BOUND x2812 0
 UP BOUND x2812 1
 LO BOUND x2813 0
 UP BOUND x2813 1
 LO BOUND x2814 0
 UP BOUND x2814 1
 LO BOUND x2815 0
 UP BOUND x2815 1
 LO BOUND x2816 0
 UP BOUND x2816 1
 LO BOUND x2817 0
 UP BOUND x2817 1
 LO BOUND x2818 0
 UP BOUND x2818 1
 LO BOUND x2819 0
 UP BOUND x2819 1
 LO BOUND x2820 0
 UP BOUND x2820 1
 LO BOUND x2821 0
 UP BOUND x2821 1
 LO BOUND x2822 0
 UP BOUND x2822 1
 LO BOUND x2823 0
 UP BOUND x2823 1
 LO BOUND x2824 0
 UP BOUND x2824 1
 LO BOUND x2825 0
 UP BOUND x2825 1
 LO BOUND x2826 0
 UP BOUND x2826 1
 LO BOUND x2827 0
 UP BOUND x2827 1
 LO BOUND x2828 0
 UP BOUND x2828 1
 LO BOUND x2829 0
 UP BOUND x2829 1
 LO BOUND x2830 0
 UP BOUND x2830 1
 LO BOUND x2831 0
 UP BOUND x2831 1
 LO BOUND x2832 0
 UP BOUND x2832 1
 LO BOUND x2833 0
 UP BOUND x2833 1
 LO BOUND x2834 0
 UP BOUND x2834 1
 LO BOUND x2835 0
 UP BOUND x2835 1
 LO BOUND x2836 0
 UP BOUND x2836 1
 LO BOUND x2837 0
 UP BOUND x2837 1
 LO BOUND x2838 0
 UP BOUND x2838 1
 LO BOUND x2839 0
 UP BOUND x2839 1
 LO BOUND x2840 0
 UP BOUND x2840 1
 LO BOUND x2841 0
 UP BOUND x2841 1
 LO BOUND x2842 0
 UP BOUND x2842 1
 LO BOUND x2843 0
 UP BOUND x2843 1
 LO BOUND x2844 0
 UP BOUND x2844 1
 LO BOUND x2845 0
 UP BOUND x2845 1
 LO BOUND x2846 0
 UP BOUND x2846 1
 LO BOUND x2847 0
 UP BOUND x2847 1
 LO BOUND x2848 0
 UP BOUND x2848 1
 LO BOUND x2849 0
 UP BOUND x2849 1
 LO BOUND x2850 0
 UP BOUND x2850 1
 LO BOUND x2851 0
 UP BOUND x2851 1
 LO BOUND x2852 0
 UP BOUND x2852 1
 LO BOUND x2853 0
 UP BOUND x2853 1
 LO BOUND x2854 0
 UP BOUND x2854 1
 LO BOUND x2855 0
 UP BOUND x2855 1
 LO BOUND x2856 0
 UP BOUND x2856 1
 LO BOUND x2857 0
 UP BOUND x2857 1
 LO BOUND x2858 0
 UP BOUND x2858 1
 LO BOUND x2859 0
 UP BOUND x2859 1
 LO BOUND x2860 0
 UP BOUND x2860 1
 LO BOUND x2861 0
 UP BOUND x2861 1
 LO BOUND x2862 0
 UP BOUND x2862 1
 LO BOUND x2863 0
 UP BOUND x2863 1
 LO BOUND x2864 0
 UP BOUND x2864 1
 LO BOUND x2865 0
 UP BOUND x2865 1
 LO BOUND x2866 0
 UP BOUND x2866 1
 LO BOUND x2867 0
 UP BOUND x2867 1
 LO BOUND x2868 0
 UP BOUND x2868 1
 LO BOUND x2869 0
 UP BOUND x2869 1
 LO BOUND x2870 0
 UP BOUND x2870 1
 LO BOUND x2871 0
 UP BOUND x2871 1
 LO BOUND x2872 0
 UP BOUND x2872 1
 LO BOUND x2873 0
 UP BOUND x2873 1
 LO BOUND x2874 0
 UP BOUND x2874 1
 LO BOUND x2875 0
 UP BOUND x2875 1
 LO BOUND x2876 0
 UP BOUND x2876 1
 LO BOUND x2877 0
 UP BOUND x2877 1
 LO BOUND x2878 0
 UP BOUND x2878 1
 LO BOUND x2879 0
 UP BOUND x2879 1
 LO BOUND x2880 0
 UP BOUND x2880 1
 LO BOUND x2881 0
 UP BOUND x2881 1
 LO BOUND x2882 0
 UP BOUND x2882 1
 LO BOUND x2883 0
 UP BOUND x2883 1
 LO BOUND x2884 0
 UP BOUND x2884 1
 LO BOUND x2885 0
 UP BOUND x2885 1
 LO BOUND x2886 0
 UP BOUND x2886 1
 LO BOUND x2887 0
 UP BOUND x2887 1
 LO BOUND x2888 0
 UP BOUND x2888 1
 LO BOUND x2889 0
 UP BOUND x2889 1
 LO BOUND x2890 0
 UP BOUND x2890 1
 LO BOUND x2891 0
 UP BOUND x2891 1
 LO BOUND x2892 0
 UP BOUND x2892 1
 LO BOUND x2893 0
 UP BOUND x2893 1
 LO BOUND x2894 0
 UP BOUND x2894 1
 LO BOUND x2895 0
 UP BOUND x2895 1
 LO BOUND x2896 0
 UP BOUND x2896 1
 LO BOUND x2897 0
 UP BOUND x2897 1
 LO BOUND x2898 0
 UP BOUND x2898 1
 LO BOUND x2899 0
 UP BOUND x2899 1
 LO BOUND x2900 0
 UP BOUND x2900 1
 LO BOUND x2901 0
 UP BOUND x2901 1
 LO BOUND x2902 0
 UP BOUND x2902 1
 LO BOUND x2903 0
 UP BOUND x2903 1
 LO BOUND x2904 0
 UP BOUND x2904 1
 LO BOUND x2905 0
 UP BOUND x2905 1
 LO BOUND x2906 0
 UP BOUND x2906 1
 LO BOUND x2907 0
 UP BOUND x2907 1
 LO BOUND x2908 0
 UP BOUND x2908 1
 LO BOUND x2909 0
 UP BOUND x2909 1
 LO BOUND x2910 0
 UP BOUND x2910 1
 LO BOUND x2911 0
 UP BOUND x2911 1
 LO BOUND x2912 0
 UP BOUND x2912 1
 LO BOUND x2913 0
 UP BOUND x2913 1
 LO BOUND x2914 0
 UP BOUND x2914 1
 LO BOUND x2915 0
 UP BOUND x2915 1
 LO BOUND x2916 0
 UP BOUND x2916 1
 LO BOUND x2917 0
 UP BOUND x2917 1
 LO BOUND x2918 0
 UP BOUND x2918 1
 LO BOUND x2919 0
 UP BOUND x2919 1
 LO BOUND x2920 0
 UP BOUND x2920 1
 LO BOUND x2921 0
 UP BOUND x2921 1
 LO BOUND x2922 0
 UP BOUND x2922 1
 LO BOUND x2923 0
 UP BOUND x2923 1
 LO BOUND x2924 0
 UP BOUND x2924 1
 LO BOUND x2925 0
 UP BOUND x2925 1
 LO BOUND x2926 0
 UP BOUND x2926 1
 LO BOUND x2927 0
 UP BOUND x2927 1
 LO BOUND x2928 0
 UP BOUND x2928 1
 LO BOUND x2929 0
 UP BOUND x2929 1
 LO BOUND x2930 0
 UP BOUND x2930 1
 LO BOUND x2931 0
 UP BOUND x2931 1
 LO BOUND x2932 0
 UP BOUND x2932 1
 LO BOUND x2933 0
 UP BOUND x2933 1
 LO BOUND x2934 0
 UP BOUND x2934 1
 LO BOUND x2935 0
 UP BOUND x2935 1
 LO BOUND x2936 0
 UP BOUND x2936 1
 LO BOUND x2937 0
 UP BOUND x2937 1
 LO BOUND x2938 0
 UP BOUND x2938 1
 LO BOUND x2939 0
 UP BOUND x2939 1
 LO BOUND x2940 0
 UP BOUND x2940 1
 LO BOUND x2941 0
 UP BOUND x2941 1
 LO BOUND x2942 0
 UP BOUND x2942 1
 LO BOUND x2943 0
 UP BOUND x2943 1
 LO BOUND x2944 0
 UP BOUND x2944 1
 LO BOUND x2945 0
 UP BOUND x2945 1
 LO BOUND x2946 0
 UP BOUND x2946 1
 LO BOUND x2947 0
 UP BOUND x2947 1
 LO BOUND x2948 0
 UP BOUND x2948 1
 LO BOUND x2949 0
 UP BOUND x2949 1
 LO BOUND x2950 0
 UP BOUND x2950 1
 LO BOUND x2951 0
 UP BOUND x2951 1
 LO BOUND x2952 0
 UP BOUND x2952 1
 LO BOUND x2953 0
 UP BOUND x2953 1
 LO BOUND x2954 0
 UP BOUND x2954 1
 LO BOUND x2955 0
 UP BOUND x2955 1
 LO BOUND x2956 0
 UP BOUND x2956 1
 LO BOUND x2957 0
 UP BOUND x2957 1
 LO BOUND x2958 0
 UP BOUND x2958 1
 LO BOUND x2959 0
 UP BOUND x2959 1
 LO BOUND x2960 0
 UP BOUND x2960 1
 LO BOUND x2961 0
 UP BOUND x2961 1
 LO BOUND x2962 0
 UP BOUND x2962 1
 LO BOUND x2963 0
 UP BOUND x2963 1
 LO BOUND x2964 0
 UP BOUND x2964 1
 LO BOUND x2965 0
 UP BOUND x2965 1
 LO BOUND x2966 0
 UP BOUND x2966 1
 LO BOUND x2967 0
 UP BOUND x2967 1
 LO BOUND x2968 0
 UP BOUND x2968 1
 LO BOUND x2969 0
 UP BOUND x2969 1
 LO BOUND x2970 0
 UP BOUND x2970 1
 LO BOUND x2971 0
 UP BOUND x2971 1
 LO BOUND x2972 0
 UP BOUND x2972 1
 LO BOUND x2973 0
 UP BOUND x2973 1
 LO BOUND x2974 0
 UP BOUND x2974 1
 LO BOUND x2975 0
 UP BOUND x2975 1
 LO BOUND x2976 0
 UP BOUND x2976 1
 LO BOUND x2977 0
 UP BOUND x2977 1
 LO BOUND x2978 0
 UP BOUND x2978 1
 LO BOUND x2979 0
 UP BOUND x2979 1
 LO BOUND x2980 0
 UP BOUND x2980 1
 LO BOUND x2981 0
 UP BOUND x2981 1
 LO BOUND x2982 0
 UP BOUND x2982 1
 LO BOUND x2983 0
 UP BOUND x2983 1
 LO BOUND x2984 0
 UP BOUND x2984 1
 LO BOUND x2985 0
 UP BOUND x2985 1
 LO BOUND x2986 0
 UP BOUND x2986 1
 LO BOUND x2987 0
 UP BOUND x2987 1
 LO BOUND x2988 0
 UP BOUND x2988 1
 LO BOUND x2989 0
 UP BOUND x2989 1
 LO BOUND x2990 0
 UP BOUND x2990 1
 LO BOUND x2991 0
 UP BOUND x2991 1
 LO BOUND x2992 0
 UP BOUND x2992 1
 LO BOUND x2993 0
 UP BOUND x2993 1
 LO BOUND x2994 0
 UP BOUND x2994 1
 LO BOUND x2995 0
 UP BOUND x2995 1
 LO BOUND x2996 0
 UP BOUND x2996 1
 LO BOUND x2997 0
 UP BOUND x2997 1
 LO BOUND x2998 0
 UP BOUND x2998 1
 LO BOUND x2999 0
 UP BOUND x2999 1
 LO BOUND x3000 0
 UP BOUND x3000 1
 LO BOUND x3001 0
 UP BOUND x3001 1
 LO BOUND x3002 0
 UP BOUND x3002 1
 LO BOUND x3003 0
 UP BOUND x3003 1
 LO BOUND x3004 0
 UP BOUND x3004 1
 LO BOUND x3005 0
 UP BOUND x3005 1
 LO BOUND x3006 0
 UP BOUND x3006 1
 LO BOUND x3007 0
 UP BOUND x3007 1
 LO BOUND x3008 0
 UP BOUND x3008 1
 LO BOUND x3009 0
 UP BOUND x3009 1
 LO BOUND x3010 0
 UP BOUND x3010 1
 LO BOUND x3011 0
 UP BOUND x3011 1
 LO BOUND x3012 0
 UP BOUND x3012 1
 LO BOUND x3013 0
 UP BOUND x3013 1
 LO BOUND x3014 0
 UP BOUND x3014 1
 LO BOUND x3015 0
 UP BOUND x3015 1
 LO BOUND x3016 0
 UP BOUND x3016 1
 LO BOUND x3017 0
 UP BOUND x3017 1
 LO BOUND x3018 0
 UP BOUND x3018 1
 LO BOUND x3019 0
 UP BOUND x3019 1
 LO BOUND x3020 0
 UP BOUND x3020 1
 LO BOUND x3021 0
 UP BOUND x3021 1
 LO BOUND x3022 0
 UP BOUND x3022 1
 LO BOUND x3023 0
 UP BOUND x3023 1
 LO BOUND x3024 0
 UP BOUND x3024 1
 LO BOUND x3025 0
 UP BOUND x3025 1
 LO BOUND x3026 0
 UP BOUND x3026 1
 LO BOUND x3027 0
 UP BOUND x3027 1
 LO BOUND x3028 0
 UP BOUND x3028 1
 LO BOUND x3029 0
 UP BOUND x3029 1
 LO BOUND x3030 0
 UP BOUND x3030 1
 LO BOUND x3031 0
 UP BOUND x3031 1
 LO BOUND x3032 0
 UP BOUND x3032 1
 LO BOUND x3033 0
 UP BOUND x3033 1
 LO BOUND x3034 0
 UP BOUND x3034 1
 LO BOUND x3035 0
 UP BOUND x3035 1
 LO BOUND x3036 0
 UP BOUND x3036 1
 LO BOUND x3037 0
 UP BOUND x3037 1
 LO BOUND x3038 0
 UP BOUND x3038 1
 LO BOUND x3039 0
 UP BOUND x3039 1
 LO BOUND x3040 0
 UP BOUND x3040 1
 LO BOUND x3041 0
 UP BOUND x3041 1
 LO BOUND x3042 0
 UP BOUND x3042 1
 LO BOUND x3043 0
 UP BOUND x3043 1
 LO BOUND x3044 0
 UP BOUND x3044 1
 LO BOUND x3045 0
 UP BOUND x3045 1
 LO BOUND x3046 0
 UP BOUND x3046 1
 LO BOUND x3047 0
 UP BOUND x3047 1
 LO BOUND x3048 0
 UP BOUND x3048 1
 LO BOUND x3049 0
 UP BOUND x3049 1
 LO BOUND x3050 0
 UP BOUND x3050 1
 LO BOUND x3051 0
 UP BOUND x3051 1
 LO BOUND x3052 0
 UP BOUND x3052 1
 LO BOUND x3053 0
 UP BOUND x3053 1
 LO BOUND x3054 0
 UP BOUND x3054 1
 LO BOUND x3055 0
 UP BOUND x3055 1
 LO BOUND x3056 0
 UP BOUND x3056 1
 LO BOUND x3057 0
 UP BOUND x3057 1
 LO BOUND x3058 0
 UP BOUND x3058 1
 LO BOUND x3059 0
 UP BOUND x3059 1
 LO BOUND x3060 0
 UP BOUND x3060 1
 LO BOUND x3061 0
 UP BOUND x3061 1
 LO BOUND x3062 0
 UP BOUND x3062 1
 LO BOUND x3063 0
 UP BOUND x3063 1
 LO BOUND x3064 0
 UP BOUND x3064 1
 LO BOUND x3065 0
 UP BOUND x3065 1
 LO BOUND x3066 0
 UP BOUND x3066 1
 LO BOUND x3067 0
 UP BOUND x3067 1
 LO BOUND x3068 0
 UP BOUND x3068 1
 LO BOUND x3069 0
 UP BOUND x3069 1
 LO BOUND x3070 0
 UP BOUND x3070 1
 LO BOUND x3071 0
 UP BOUND x3071 1
 LO BOUND x3072 0
 UP BOUND x3072 1
 LO BOUND x3073 0
 UP BOUND x3073 1
 LO BOUND x3074 0
 UP BOUND x3074 1
 LO BOUND x3075 0
 UP BOUND x3075 1
 LO BOUND x3076 0
 UP BOUND x3076 1
 LO BOUND x3077 0
 UP BOUND x3077 1
 LO BOUND x3078 0
 UP BOUND x3078 1
 LO BOUND x3079 0
 UP BOUND x3079 1
 LO BOUND x3080 0
 UP BOUND x3080 1
 LO BOUND x3081 0
 UP BOUND x3081 1
 LO BOUND x3082 0
 UP BOUND x3082 1
 LO BOUND x3083 0
 UP BOUND x3083 1
 LO BOUND x3084 0
 UP BOUND x3084 1
 LO BOUND x3085 0
 UP BOUND x3085 1
 LO BOUND x3086 0
 UP BOUND x3086 1
 LO BOUND x3087 0
 UP BOUND x3087 1
 LO BOUND x3088 0
 UP BOUND x3088 1
 LO BOUND x3089 0
 UP BOUND x3089 1
 LO BOUND x3090 0
 UP BOUND x3090 1
 LO BOUND x3091 0
 UP BOUND x3091 1
 LO BOUND x3092 0
 UP BOUND x3092 1
 LO BOUND x3093 0
 UP BOUND x3093 1
 LO BOUND x3094 0
 UP BOUND x3094 1
 LO BOUND x3095 0
 UP BOUND x3095 1
 LO BOUND x3096 0
 UP BOUND x3096 1
 LO BOUND x3097 0
 UP BOUND x3097 1
 LO BOUND x3098 0
 UP BOUND x3098 1
 LO BOUND x3099 0
 UP BOUND x3099 1
 LO BOUND x3100 0
 UP BOUND x3100 1
 LO BOUND x3101 0
 UP BOUND x3101 1
 LO BOUND x3102 0
 UP BOUND x3102 1
 LO BOUND x3103 0
 UP BOUND x3103 1
 LO BOUND x3104 0
 UP BOUND x3104 1
 LO BOUND x3105 0
 UP BOUND x3105 1
 LO BOUND x3106 0
 UP BOUND x3106 1
 LO BOUND x3107 0
 UP BOUND x3107 1
 LO BOUND x3108 0
 UP BOUND x3108 1
 LO BOUND x3109 0
 UP BOUND x3109 1
 LO BOUND x3110 0
 UP BOUND x3110 1
 LO BOUND x3111 0
 UP BOUND x3111 1
 LO BOUND x3112 0
 UP BOUND x3112 1
 LO BOUND x3113 0
 UP BOUND x3113 1
 LO BOUND x3114 0
 UP BOUND x3114 1
 LO BOUND x3115 0
 UP BOUND x3115 1
 LO BOUND x3116 0
 UP BOUND x3116 1
 LO BOUND x3117 0
 UP BOUND x3117 1
 LO BOUND x3118 0
 UP BOUND x3118 1
 LO BOUND x3119 0
 UP BOUND x3119 1
 LO BOUND x3120 0
 UP BOUND x3120 1
 LO BOUND x3121 0
 UP BOUND x3121 1
 LO BOUND x3122 0
 UP BOUND x3122 1
 LO BOUND x3123 0
 UP BOUND x3123 1
 LO BOUND x3124 0
 UP BOUND x3124 1
 LO BOUND x3125 0
 UP BOUND x3125 1
 LO BOUND x3126 0
 UP BOUND x3126 1
 LO BOUND x3127 0
 UP BOUND x3127 1
 LO BOUND x3128 0
 UP BOUND x3128 1
 LO BOUND x3129 0
 UP BOUND x3129 1
 LO BOUND x3130 0
 UP BOUND x3130 1
 LO BOUND x3131 0
 UP BOUND x3131 1
 LO BOUND x3132 0
 UP BOUND x3132 1
 LO BOUND x3133 0
 UP BOUND x3133 1
 LO BOUND x3134 0
 UP BOUND x3134 1
 LO BOUND x3135 0
 UP BOUND x3135 1
 LO BOUND x3136 0
 UP BOUND x3136 1
 LO BOUND x3137 0
 UP BOUND x3137 1
 LO BOUND x3138 0
 UP BOUND x3138 1
 LO BOUND x3139 0
 UP BOUND x3139 1
 LO BOUND x3140 0
 UP BOUND x3140 1
 LO BOUND x3141 0
 UP BOUND x3141 1
 LO BOUND x3142 0
 UP BOUND x3142 1
 LO BOUND x3143 0
 UP BOUND x3143 1
 LO BOUND x3144 0
 UP BOUND x3144 1
 LO BOUND x3145 0
 UP BOUND x3145 1
 LO BOUND x3146 0
 UP BOUND x3146 1
 LO BOUND x3147 0
 UP BOUND x3147 1
 LO BOUND x3148 0
 UP BOUND x3148 1
 LO BOUND x3149 0
 UP BOUND x3149 1
 LO BOUND x3150 0
 UP BOUND x3150 1
 LO BOUND x3151 0
 UP BOUND x3151 1
 LO BOUND x3152 0
 UP BOUND x3152 1
 LO BOUND x3153 0
 UP BOUND x3153 1
 LO BOUND x3154 0
 UP BOUND x3154 1
 LO BOUND x3155 0
 UP BOUND x3155 1
 LO BOUND x3156 0
 UP BOUND x3156 1
 LO BOUND x3157 0
 UP BOUND x3157 1
 LO BOUND x3158 0
 UP BOUND x3158 1
 LO BOUND x3159 0
 UP BOUND x3159 1
 LO BOUND x3160 0
 UP BOUND x3160 1
 LO BOUND x3161 0
 UP BOUND x3161 1
 LO BOUND x3162 0
 UP BOUND x3162 1
 LO BOUND x3163 0
 UP BOUND x3163 1
 LO BOUND x3164 0
 UP BOUND x3164 1
 LO BOUND x3165 0
 UP BOUND x3165 1
 LO BOUND x3166 0
 UP BOUND x3166 1
 LO BOUND x3167 0
 UP BOUND x3167 1
 LO BOUND x3168 0
 UP BOUND x3168 1
 LO BOUND x3169 0
 UP BOUND x3169 1
 LO BOUND x3170 0
 UP BOUND x3170 1
 LO BOUND x3171 0
 UP BOUND x3171 1
 LO BOUND x3172 0
 UP BOUND x3172 1
 LO BOUND x3173 0
 UP BOUND x3173 1
 LO BOUND x3174 0
 UP BOUND x3174 1
 LO BOUND x3175 0
 UP BOUND x3175 1
 LO BOUND x3176 0
 UP BOUND x3176 1
 LO BOUND x3177 0
 UP BOUND x3177 1
 LO BOUND x3178 0
 UP BOUND x3178 1
 LO BOUND x3179 0
 UP BOUND x3179 1
 LO BOUND x3180 0
 UP BOUND x3180 1
 LO BOUND x3181 0
 UP BOUND x3181 1
 LO BOUND x3182 0
 UP BOUND x3182 1
 LO BOUND x3183 0
 UP BOUND x3183 1
 LO BOUND x3184 0
 UP BOUND x3184 1
 LO BOUND x3185 0
 UP BOUND x3185 1
 LO BOUND x3186 0
 UP BOUND x3186 1
 LO BOUND x3187 0
 UP BOUND x3187 1
 LO BOUND x3188 0
 UP BOUND x3188 1
 LO BOUND x3189 0
 UP BOUND x3189 1
 LO BOUND x3190 0
 UP BOUND x3190 1
 LO BOUND x3191 0
 UP BOUND x3191 1
 LO BOUND x3192 0
 UP BOUND x3192 1
 LO BOUND x3193 0
 UP BOUND x3193 1
 LO BOUND x3194 0
 UP BOUND x3194 1
 LO BOUND x3195 0
 UP BOUND x3195 1
 LO BOUND x3196 0
 UP BOUND x3196 1
 LO BOUND x3197 0
 UP BOUND x3197 1
 LO BOUND x3198 0
 UP BOUND x3198 1
 LO BOUND x3199 0
 UP BOUND x3199 1
 LO BOUND x3200 0
 UP BOUND x3200 1
 LO BOUND x3201 0
 UP BOUND x3201 1
 LO BOUND x3202 0
 UP BOUND x3202 1
 LO BOUND x3203 0
 UP BOUND x3203 1
 LO BOUND x3204 0
 UP BOUND x3204 1
 LO BOUND x3205 0
 UP BOUND x3205 1
 LO BOUND x3206 0
 UP BOUND x3206 1
 LO BOUND x3207 0
 UP BOUND x3207 1
 LO BOUND x3208 0
 UP BOUND x3208 1
 LO BOUND x3209 0
 UP BOUND x3209 1
 LO BOUND x3210 0
 UP BOUND x3210 1
 LO BOUND x3211 0
 UP BOUND x3211 1
 LO BOUND x3212 0
 UP BOUND x3212 1
 LO BOUND x3213 0
 UP BOUND x3213 1
 LO BOUND x3214 0
 UP BOUND x3214 1
 LO BOUND x3215 0
 UP BOUND x3215 1
 LO BOUND x3216 0
 UP BOUND x3216 1
 LO BOUND x3217 0
 UP BOUND x3217 1
 LO BOUND x3218 0
 UP BOUND x3218 1
 LO BOUND x3219 0
 UP BOUND x3219 1
 LO BOUND x3220 0
 UP BOUND x3220 1
 LO BOUND x3221 0
 UP BOUND x3221 1
 LO BOUND x3222 0
 UP BOUND x3222 1
 LO BOUND x3223 0
 UP BOUND x3223 1
 LO BOUND x3224 0
 UP BOUND x3224 1
 LO BOUND x3225 0
 UP BOUND x3225 1
 LO BOUND x3226 0
 UP BOUND x3226 1
 LO BOUND x3227 0
 UP BOUND x3227 1
 LO BOUND x3228 0
 UP BOUND x3228 1
 LO BOUND x3229 0
 UP BOUND x3229 1
 LO BOUND x3230 0
 UP BOUND x3230 1
 LO BOUND x3231 0
 UP BOUND x3231 1
 LO BOUND x3232 0
 UP BOUND x3232 1
 LO BOUND x3233 0
 UP BOUND x3233 1
 LO BOUND x3234 0
 UP BOUND x3234 1
 LO BOUND x3235 0
 UP BOUND x3235 1
 LO BOUND x3236 0
 UP BOUND x3236 1
 LO BOUND x3237 0
 UP BOUND x3237 1
 LO BOUND x3238 0
 UP BOUND x3238 1
 LO BOUND x3239 0
 UP BOUND x3239 1
 LO BOUND x3240 0
 UP BOUND x3240 1
 LO BOUND x3241 0
 UP BOUND x3241 1
 LO BOUND x3242 0
 UP BOUND x3242 1
 LO BOUND x3243 0
 UP BOUND x3243 1
 LO BOUND x3244 0
 UP BOUND x3244 1
 LO BOUND x3245 0
 UP BOUND x3245 1
 LO BOUND x3246 0
 UP BOUND x3246 1
 LO BOUND x3247 0
 UP BOUND x3247 1
 LO BOUND x3248 0
 UP BOUND x3248 1
 LO BOUND x3249 0
 UP BOUND x3249 1
 LO BOUND x3250 0
 UP BOUND x3250 1
 LO BOUND x3251 0
 UP BOUND x3251 1
 LO BOUND x3252 0
 UP BOUND x3252 1
 LO BOUND x3253 0
 UP BOUND x3253 1
 LO BOUND x3254 0
 UP BOUND x3254 1
 LO BOUND x3255 0
 UP BOUND x3255 1
 LO BOUND x3256 0
 UP BOUND x3256 1
 LO BOUND x3257 0
 UP BOUND x3257 1
 LO BOUND x3258 0
 UP BOUND x3258 1
 LO BOUND x3259 0
 UP BOUND x3259 1
 LO BOUND x3260 0
 UP BOUND x3260 1
 LO BOUND x3261 0
 UP BOUND x3261 1
 LO BOUND x3262 0
 UP BOUND x3262 1
 LO BOUND x3263 0
 UP BOUND x3263 1
 LO BOUND x3264 0
 UP BOUND x3264 1
 LO BOUND x3265 0
 UP BOUND x3265 1
 LO BOUND x3266 0
 UP BOUND x3266 1
 LO BOUND x3267 0
 UP BOUND x3267 1
 LO BOUND x3268 0
 UP BOUND x3268 1
 LO BOUND x3269 0
 UP BOUND x3269 1
 LO BOUND x3270 0
 UP BOUND x3270 1
 LO BOUND x3271 0
 UP BOUND x3271 1
 LO BOUND x3272 0
 UP BOUND x3272 1
 LO BOUND x3273 0
 UP BOUND x3273 1
 LO BOUND x3274 0
 UP BOUND x3274 1
 LO BOUND x3275 0
 UP BOUND x3275 1
 LO BOUND x3276 0
 UP BOUND x3276 1
 LO BOUND x3277 0
 UP BOUND x3277 1
 LO BOUND x3278 0
 UP BOUND x3278 1
 LO BOUND x3279 0
 UP BOUND x3279 1
 LO BOUND x3280 0
 UP BOUND x3280 1
 LO BOUND x3281 0
 UP BOUND x3281 1
 LO BOUND x3282 0
 UP BOUND x3282 1
 LO BOUND x3283 0
 UP BOUND x3283 1
 LO BOUND x3284 0
 UP BOUND x3284 1
 LO BOUND x3285 0
 UP BOUND x3285 1
 LO BOUND x3286 0
 UP BOUND x3286 1
 LO BOUND x3287 0
 UP BOUND x3287 1
 LO BOUND x3288 0
 UP BOUND x3288 1
 LO BOUND x3289 0
 UP BOUND x3289 1
 LO BOUND x3290 0
 UP BOUND x3290 1
 LO BOUND x3291 0
 UP BOUND x3291 1
 LO BOUND x3292 0
 UP BOUND x3292 1
 LO BOUND x3293 0
 UP BOUND x3293 1
 LO BOUND x3294 0
 UP BOUND x3294 1
 LO BOUND x3295 0
 UP BOUND x3295 1
 LO BOUND x3296 0
 UP BOUND x3296 1
 LO BOUND x3297 0
 UP BOUND x3297 1
 LO BOUND x3298 0
 UP BOUND x3298 1
 LO BOUND x3299 0
 UP BOUND x3299 1
 LO BOUND x3300 0
 UP BOUND x3300 1
 LO BOUND x3301 0
 UP BOUND x3301 1
 LO BOUND x3302 0
 UP BOUND x3302 1
 LO BOUND x3303 0
 UP BOUND x3303 1
 LO BOUND x3304 0
 UP BOUND x3304 1
 LO BOUND x3305 0
 UP BOUND x3305 1
 LO BOUND x3306 0
 UP BOUND x3306 1
 LO BOUND x3307 0
 UP BOUND x3307 1
 LO BOUND x3308 0
 UP BOUND x3308 1
 LO BOUND x3309 0
 UP BOUND x3309 1
 LO BOUND x3310 0
 UP BOUND x3310 1
 LO BOUND x3311 0
 UP BOUND x3311 1
 LO BOUND x3312 0
 UP BOUND x3312 1
 LO BOUND x3313 0
 UP BOUND x3313 1
 LO BOUND x3314 0
 UP BOUND x3314 1
 LO BOUND x3315 0
 UP BOUND x3315 1
 LO BOUND x3316 0
 UP BOUND x3316 1
 LO BOUND x3317 0
 UP BOUND x3317 1
 LO BOUND x3318 0
 UP BOUND x3318 1
 LO BOUND x3319 0
 UP BOUND x3319 1
 LO BOUND x3320 0
 UP BOUND x3320 1
 LO BOUND x3321 0
 UP BOUND x3321 1
 LO BOUND x3322 0
 UP BOUND x3322 1
 LO BOUND x3323 0
 UP BOUND x3323 1
 LO BOUND x3324 0
 UP BOUND x3324 1
 LO BOUND x3325 0
 UP BOUND x3325 1
 LO BOUND x3326 0
 UP BOUND x3326 1
 LO BOUND x3327 0
 UP BOUND x3327 1
 LO BOUND x3328 0
 UP BOUND x3328 1
 LO BOUND x3329 0
 UP BOUND x3329 1
 LO BOUND x3330 0
 UP BOUND x3330 1
 LO BOUND x3331 0
 UP BOUND x3331 1
 LO BOUND x3332 0
 UP BOUND x3332 1
 LO BOUND x3333 0
 UP BOUND x3333 1
 LO BOUND x3334 0
 UP BOUND x3334 1
 LO BOUND x3335 0
 UP BOUND x3335 1
 LO BOUND x3336 0
 UP BOUND x3336 1
 LO BOUND x3337 0
 UP BOUND x3337 1
 LO BOUND x3338 0
 UP BOUND x3338 1
 LO BOUND x3339 0
 UP BOUND x3339 1
 LO BOUND x3340 0
 UP BOUND x3340 1
 LO BOUND x3341 0
 UP BOUND x3341 1
 LO BOUND x3342 0
 UP BOUND x3342 1
 LO BOUND x3343 0
 UP BOUND x3343 1
 LO BOUND x3344 0
 UP BOUND x3344 1
 LO BOUND x3345 0
 UP BOUND x3345 1
 LO BOUND x3346 0
 UP BOUND x3346 1
 LO BOUND x3347 0
 UP BOUND x3347 1
 LO BOUND x3348 0
 UP BOUND x3348 1
 LO BOUND x3349 0
 UP BOUND x3349 1
 LO BOUND x3350 0
 UP BOUND x3350 1
 LO BOUND x3351 0
 UP BOUND x3351 1
 LO BOUND x3352 0
 UP BOUND x3352 1
 LO BOUND x3353 0
 UP BOUND x3353 1
 LO BOUND x3354 0
 UP BOUND x3354 1
 LO BOUND x3355 0
 UP BOUND x3355 1
 LO BOUND x3356 0
 UP BOUND x3356 1
 LO BOUND x3357 0
 UP BOUND x3357 1
 LO BOUND x3358 0
 UP BOUND x3358 1
 LO BOUND x3359 0
 UP BOUND x3359 1
 LO BOUND x3360 0
 UP BOUND x3360 1
 LO BOUND x3361 0
 UP BOUND x3361 1
 LO BOUND x3362 0
 UP BOUND x3362 1
 LO BOUND x3363 0
 UP BOUND x3363 1
 LO BOUND x3364 0
 UP BOUND x3364 1
 LO BOUND x3365 0
 UP BOUND x3365 1
 LO BOUND x3366 0
 UP BOUND x3366 1
 LO BOUND x3367 0
 UP BOUND x3367 1
 LO BOUND x3368 0
 UP BOUND x3368 1
 LO BOUND x3369 0
 UP BOUND x3369 1
 LO BOUND x3370 0
 UP BOUND x3370 1
 LO BOUND x3371 0
 UP BOUND x3371 1
 LO BOUND x3372 0
 UP BOUND x3372 1
 LO BOUND x3373 0
 UP BOUND x3373 1
 LO BOUND x3374 0
 UP BOUND x3374 1
 LO BOUND x3375 0
 UP BOUND x3375 1
 LO BOUND x3376 0
 UP BOUND x3376 1
 LO BOUND x3377 0
 UP BOUND x3377 1
 LO BOUND x3378 0
 UP BOUND x3378 1
 LO BOUND x3379 0
 UP BOUND x3379 1
 LO BOUND x3380 0
 UP BOUND x3380 1
 LO BOUND x3381 0
 UP BOUND x3381 1
 LO BOUND x3382 0
 UP BOUND x3382 1
 LO BOUND x3383 0
 UP BOUND x3383 1
 LO BOUND x3384 0
 UP BOUND x3384 1
 LO BOUND x3385 0
 UP BOUND x3385 1
 LO BOUND x3386 0
 UP BOUND x3386 1
 LO BOUND x3387 0
 UP BOUND x3387 1
 LO BOUND x3388 0
 UP BOUND x3388 1
 LO BOUND x3389 0
 UP BOUND x3389 1
 LO BOUND x3390 0
 UP BOUND x3390 1
 LO BOUND x3391 0
 UP BOUND x3391 1
 LO BOUND x3392 0
 UP BOUND x3392 1
 LO BOUND x3393 0
 UP BOUND x3393 1
 LO BOUND x3394 0
 UP BOUND x3394 1
 LO BOUND x3395 0
 UP BOUND x3395 1
 LO BOUND x3396 0
 UP BOUND x3396 1
 LO BOUND x3397 0
 UP BOUND x3397 1
 LO BOUND x3398 0
 UP BOUND x3398 1
 LO BOUND x3399 0
 UP BOUND x3399 1
 LO BOUND x3400 0
 UP BOUND x3400 1
 LO BOUND x3401 0
 UP BOUND x3401 1
 LO BOUND x3402 0
 UP BOUND x3402 1
 LO BOUND x3403 0
 UP BOUND x3403 1
 LO BOUND x3404 0
 UP BOUND x3404 1
 LO BOUND x3405 0
 UP BOUND x3405 1
 LO BOUND x3406 0
 UP BOUND x3406 1
 LO BOUND x3407 0
 UP BOUND x3407 1
 LO BOUND x3408 0
 UP BOUND x3408 1
 LO BOUND x3409 0
 UP BOUND x3409 1
 LO BOUND x3410 0
 UP BOUND x3410 1
 LO BOUND x3411 0
 UP BOUND x3411 1
 LO BOUND x3412 0
 UP BOUND x3412 1
 LO BOUND x3413 0
 UP BOUND x3413 1
 LO BOUND x3414 0
 UP BOUND x3414 1
 LO BOUND x3415 0
 UP BOUND x3415 1
 LO BOUND x3416 0
 UP BOUND x3416 1
 LO BOUND x3417 0
 UP BOUND x3417 1
 LO BOUND x3418 0
 UP BOUND x3418 1
 LO BOUND x3419 0
 UP BOUND x3419 1
 LO BOUND x3420 0
 UP BOUND x3420 1
 LO BOUND x3421 0
 UP BOUND x3421 1
 LO BOUND x3422 0
 UP BOUND x3422 1
 LO BOUND x3423 0
 UP BOUND x3423 1
 LO BOUND x3424 0
 UP BOUND x3424 1
 LO BOUND x3425 0
 UP BOUND x3425 1
 LO BOUND x3426 0
 UP BOUND x3426 1
 LO BOUND x3427 0
 UP BOUND x3427 1
 LO BOUND x3428 0
 UP BOUND x3428 1
 LO BOUND x3429 0
 UP BOUND x3429 1
 LO BOUND x3430 0
 UP BOUND x3430 1
 LO BOUND x3431 0
 UP BOUND x3431 1
 LO BOUND x3432 0
 UP BOUND x3432 1
 LO BOUND x3433 0
 UP BOUND x3433 1
 LO BOUND x3434 0
 UP BOUND x3434 1
 LO BOUND x3435 0
 UP BOUND x3435 1
 LO BOUND x3436 0
 UP BOUND x3436 1
 LO BOUND x3437 0
 UP BOUND x3437 1
 LO BOUND x3438 0
 UP BOUND x3438 1
 LO BOUND x3439 0
 UP BOUND x3439 1
 LO BOUND x3440 0
 UP BOUND x3440 1
 LO BOUND x3441 0
 UP BOUND x3441 1
 LO BOUND x3442 0
 UP BOUND x3442 1
 LO BOUND x3443 0
 UP BOUND x3443 1
 LO BOUND x3444 0
 UP BOUND x3444 1
 LO BOUND x3445 0
 UP BOUND x3445 1
 LO BOUND x3446 0
 UP BOUND x3446 1
 LO BOUND x3447 0
 UP BOUND x3447 1
 LO BOUND x3448 0
 UP BOUND x3448 1
 LO BOUND x3449 0
 UP BOUND x3449 1
 LO BOUND x3450 0
 UP BOUND x3450 1
 LO BOUND x3451 0
 UP BOUND x3451 1
 LO BOUND x3452 0
 UP BOUND x3452 1
 LO BOUND x3453 0
 UP BOUND x3453 1
 LO BOUND x3454 0
 UP BOUND x3454 1
 LO BOUND x3455 0
 UP BOUND x3455 1
 LO BOUND x3456 0
 UP BOUND x3456 1
 LO BOUND x3457 0
 UP BOUND x3457 1
 LO BOUND x3458 0
 UP BOUND x3458 1
 LO BOUND x3459 0
 UP BOUND x3459 1
 LO BOUND x3460 0
 UP BOUND x3460 1
 LO BOUND x3461 0
 UP BOUND x3461 1
 LO BOUND x3462 0
 UP BOUND x3462 1
 LO BOUND x3463 0
 UP BOUND x3463 1
 LO BOUND x3464 0
 UP BOUND x3464 1
 LO BOUND x3465 0
 UP BOUND x3465 1
 LO BOUND x3466 0
 UP BOUND x3466 1
 LO BOUND x3467 0
 UP BOUND x3467 1
 LO BOUND x3468 0
 UP BOUND x3468 1
 LO BOUND x3469 0
 UP BOUND x3469 1
 LO BOUND x3470 0
 UP BOUND x3470 1
 LO BOUND x3471 0
 UP BOUND x3471 1
 LO BOUND x3472 0
 UP BOUND x3472 1
 LO BOUND x3473 0
 UP BOUND x3473 1
 LO BOUND x3474 0
 UP BOUND x3474 1
 LO BOUND x3475 0
 UP BOUND x3475 1
 LO BOUND x3476 0
 UP BOUND x3476 1
 LO BOUND x3477 0
 UP BOUND x3477 1
 LO BOUND x3478 0
 UP BOUND x3478 1
 LO BOUND x3479 0
 UP BOUND x3479 1
 LO BOUND x3480 0
 UP BOUND x3480 1
 LO BOUND x3481 0
 UP BOUND x3481 1
 LO BOUND x3482 0
 UP BOUND x3482 1
 LO BOUND x3483 0
 UP BOUND x3483 1
 LO BOUND x3484 0
 UP BOUND x3484 1
 LO BOUND x3485 0
 UP BOUND x3485 1
 LO BOUND x3486 0
 UP BOUND x3486 1
 LO BOUND x3487 0
 UP BOUND x3487 1
 LO BOUND x3488 0
 UP BOUND x3488 1
 LO BOUND x3489 0
 UP BOUND x3489 1
 LO BOUND x3490 0
 UP BOUND x3490 1
 LO BOUND x3491 0
 UP BOUND x3491 1
 LO BOUND x3492 0
 UP BOUND x3492 1
 LO BOUND x3493 0
 UP BOUND x3493 1
 LO BOUND x3494 0
 UP BOUND x3494 1
 LO BOUND x3495 0
 UP BOUND x3495 1
 LO BOUND x3496 0
 UP BOUND x3496 1
 LO BOUND x3497 0
 UP BOUND x3497 1
 LO BOUND x3498 0
 UP BOUND x3498 1
 LO BOUND x3499 0
 UP BOUND x3499 1
 LO BOUND x3500 0
 UP BOUND x3500 1
 LO BOUND x3501 0
 UP BOUND x3501 1
 LO BOUND x3502 0
 UP BOUND x3502 1
 LO BOUND x3503 0
 UP BOUND x3503 1
 LO BOUND x3504 0
 UP BOUND x3504 1
 LO BOUND x3505 0
 UP BOUND x3505 1
 LO BOUND x3506 0
 UP BOUND x3506 1
 LO BOUND x3507 0
 UP BOUND x3507 1
 LO BOUND x3508 0
 UP BOUND x3508 1
 LO BOUND x3509 0
 UP BOUND x3509 1
 LO BOUND x3510 0
 UP BOUND x3510 1
 LO BOUND x3511 0
 UP BOUND x3511 1
 LO BOUND x3512 0
 UP BOUND x3512 1
 LO BOUND x3513 0
 UP BOUND x3513 1
 LO BOUND x3514 0
 UP BOUND x3514 1
 LO BOUND x3515 0
 UP BOUND x3515 1
 LO BOUND x3516 0
 UP BOUND x3516 1
 LO BOUND x3517 0
 UP BOUND x3517 1
 LO BOUND x3518 0
 UP BOUND x3518 1
 LO BOUND x3519 0
 UP BOUND x3519 1
 LO BOUND x3520 0
 UP BOUND x3520 1
 LO BOUND x3521 0
 UP BOUND x3521 1
 LO BOUND x3522 0
 UP BOUND x3522 1
 LO BOUND x3523 0
 UP BOUND x3523 1
 LO BOUND x3524 0
 UP BOUND x3524 1
 LO BOUND x3525 0
 UP BOUND x3525 1
 LO BOUND x3526 0
 UP BOUND x3526 1
 LO BOUND x3527 0
 UP BOUND x3527 1
 LO BOUND x3528 0
 UP BOUND x3528 1
 LO BOUND x3529 0
 UP BOUND x3529 1
 LO BOUND x3530 0
 UP BOUND x3530 1
 LO BOUND x3531 0
 UP BOUND x3531 1
 LO BOUND x3532 0
 UP BOUND x3532 1
 LO BOUND x3533 0
 UP BOUND x3533 1
 LO BOUND x3534 0
 UP BOUND x3534 1
 LO BOUND x3535 0
 UP BOUND x3535 1
 LO BOUND x3536 0
 UP BOUND x3536 1
 LO BOUND x3537 0
 UP BOUND x3537 1
 LO BOUND x3538 0
 UP BOUND x3538 1
 LO BOUND x3539 0
 UP BOUND x3539 1
 LO BOUND x3540 0
 UP BOUND x3540 1
 LO BOUND x3541 0
 UP BOUND x3541 1
 LO BOUND x3542 0
 UP BOUND x3542 1
 LO BOUND x3543 0
 UP BOUND x3543 1
 LO BOUND x3544 0
 UP BOUND x3544 1
 LO BOUND x3545 0
 UP BOUND x3545 1
 LO BOUND x3546 0
 UP BOUND x3546 1
 LO BOUND x3547 0
 UP BOUND x3547 1
 LO BOUND x3548 0
 UP BOUND x3548 1
 LO BOUND x3549 0
 UP BOUND x3549 1
 LO BOUND x3550 0
 UP BOUND x3550 1
 LO BOUND x3551 0
 UP BOUND x3551 1
 LO BOUND x3552 0
 UP BOUND x3552 1
 LO BOUND x3553 0
 UP BOUND x3553 1
 LO BOUND x3554 0
 UP BOUND x3554 1
 LO BOUND x3555 0
 UP BOUND x3555 1
 LO BOUND x3556 0
 UP BOUND x3556 1
 LO BOUND x3557 0
 UP BOUND x3557 1
 LO BOUND x3558 0
 UP BOUND x3558 1
 LO BOUND x3559 0
 UP BOUND x3559 1
 LO BOUND x3560 0
 UP BOUND x3560 1
 LO BOUND x3561 0
 UP BOUND x3561 1
 LO BOUND x3562 0
 UP BOUND x3562 1
 LO BOUND x3563 0
 UP BOUND x3563 1
 LO BOUND x3564 0
 UP BOUND x3564 1
 LO BOUND x3565 0
 UP BOUND x3565 1
 LO BOUND x3566 0
 UP BOUND x3566 1
 LO BOUND x3567 0
 UP BOUND x3567 1
 LO BOUND x3568 0
 UP BOUND x3568 1
 LO BOUND x3569 0
 UP BOUND x3569 1
 LO BOUND x3570 0
 UP BOUND x3570 1
 LO BOUND x3571 0
 UP BOUND x3571 1
 LO BOUND x3572 0
 UP BOUND x3572 1
 LO BOUND x3573 0
 UP BOUND x3573 1
 LO BOUND x3574 0
 UP BOUND x3574 1
 LO BOUND x3575 0
 UP BOUND x3575 1
 LO BOUND x3576 0
 UP BOUND x3576 1
 LO BOUND x3577 0
 UP BOUND x3577 1
 LO BOUND x3578 0
 UP BOUND x3578 1
 LO BOUND x3579 0
 UP BOUND x3579 1
 LO BOUND x3580 0
 UP BOUND x3580 1
 LO BOUND x3581 0
 UP BOUND x3581 1
 LO BOUND x3582 0
 UP BOUND x3582 1
 LO BOUND x3583 0
 UP BOUND x3583 1
 LO BOUND x3584 0
 UP BOUND x3584 1
 LO BOUND x3585 0
 UP BOUND x3585 1
 LO BOUND x3586 0
 UP BOUND x3586 1
 LO BOUND x3587 0
 UP BOUND x3587 1
 LO BOUND x3588 0
 UP BOUND x3588 1
 LO BOUND x3589 0
 UP BOUND x3589 1
 LO BOUND x3590 0
 UP BOUND x3590 1
 LO BOUND x3591 0
 UP BOUND x3591 1
 LO BOUND x3592 0
 UP BOUND x3592 1
 LO BOUND x3593 0
 UP BOUND x3593 1
 LO BOUND x3594 0
 UP BOUND x3594 1
 LO BOUND x3595 0
 UP BOUND x3595 1
 LO BOUND x3596 0
 UP BOUND x3596 1
 LO BOUND x3597 0
 UP BOUND x3597 1
 LO BOUND x3598 0
 UP BOUND x3598 1
 LO BOUND x3599 0
 UP BOUND x3599 1
 LO BOUND x3600 0
 UP BOUND x3600 1
 LO BOUND x3601 0
 UP BOUND x3601 1
 LO BOUND x3602 0
 UP BOUND x3602 1
 LO BOUND x3603 0
 UP BOUND x3603 1
 LO BOUND x3604 0
 UP BOUND x3604 1
 LO BOUND x3605 0
 UP BOUND x3605 1
 LO BOUND x3606 0
 UP BOUND x3606 1
 LO BOUND x3607 0
 UP BOUND x3607 1
 LO BOUND x3608 0
 UP BOUND x3608 1
 LO BOUND x3609 0
 UP BOUND x3609 1
 LO BOUND x3610 0
 UP BOUND x3610 1
 LO BOUND x3611 0
 UP BOUND x3611 1
 LO BOUND x3612 0
 UP BOUND x3612 1
 LO BOUND x3613 0
 UP BOUND x3613 1
 LO BOUND x3614 0
 UP BOUND x3614 1
 LO BOUND x3615 0
 UP BOUND x3615 1
 LO BOUND x3616 0
 UP BOUND x3616 1
 LO BOUND x3617 0
 UP BOUND x3617 1
 LO BOUND x3618 0
 UP BOUND x3618 1
 LO BOUND x3619 0
 UP BOUND x3619 1
 LO BOUND x3620 0
 UP BOUND x3620 1
 LO BOUND x3621 0
 UP BOUND x3621 1
 LO BOUND x3622 0
 UP BOUND x3622 1
 LO BOUND x3623 0
 UP BOUND x3623 1
 LO BOUND x3624 0
 UP BOUND x3624 1
 LO BOUND x3625 0
 UP BOUND x3625 1
 LO BOUND x3626 0
 UP BOUND x3626 1
 LO BOUND x3627 0
 UP BOUND x3627 1
 LO BOUND x3628 0
 UP BOUND x3628 1
 LO BOUND x3629 0
 UP BOUND x3629 1
 LO BOUND x3630 0
 UP BOUND x3630 1
 LO BOUND x3631 0
 UP BOUND x3631 1
 LO BOUND x3632 0
 UP BOUND x3632 1
 LO BOUND x3633 0
 UP BOUND x3633 1
 LO BOUND x3634 0
 UP BOUND x3634 1
 LO BOUND x3635 0
 UP BOUND x3635 1
 LO BOUND x3636 0
 UP BOUND x3636 1
 LO BOUND x3637 0
 UP BOUND x3637 1
 LO BOUND x3638 0
 UP BOUND x3638 1
 LO BOUND x3639 0
 UP BOUND x3639 1
 LO BOUND x3640 0
 UP BOUND x3640 1
 LO BOUND x3641 0
 UP BOUND x3641 1
 LO BOUND x3642 0
 UP BOUND x3642 1
 LO BOUND x3643 0
 UP BOUND x3643 1
 LO BOUND x3644 0
 UP BOUND x3644 1
 LO BOUND x3645 0
 UP BOUND x3645 1
 LO BOUND x3646 0
 UP BOUND x3646 1
 LO BOUND x3647 0
 UP BOUND x3647 1
 LO BOUND x3648 0
 UP BOUND x3648 1
 LO BOUND x3649 0
 UP BOUND x3649 1
 LO BOUND x3650 0
 UP BOUND x3650 1
 LO BOUND x3651 0
 UP BOUND x3651 1
 LO BOUND x3652 0
 UP BOUND x3652 1
 LO BOUND x3653 0
 UP BOUND x3653 1
 LO BOUND x3654 0
 UP BOUND x3654 1
 LO BOUND x3655 0
 UP BOUND x3655 1
 LO BOUND x3656 0
 UP BOUND x3656 1
 LO BOUND x3657 0
 UP BOUND x3657 1
 LO BOUND x3658 0
 UP BOUND x3658 1
 LO BOUND x3659 0
 UP BOUND x3659 1
 LO BOUND x3660 0
 UP BOUND x3660 1
 LO BOUND x3661 0
 UP BOUND x3661 1
 LO BOUND x3662 0
 UP BOUND x3662 1
 LO BOUND x3663 0
 UP BOUND x3663 1
 LO BOUND x3664 0
 UP BOUND x3664 1
 LO BOUND x3665 0
 UP BOUND x3665 1
 LO BOUND x3666 0
 UP BOUND x3666 1
 LO BOUND x3667 0
 UP BOUND x3667 1
 LO BOUND x3668 0
 UP BOUND x3668 1
 LO BOUND x3669 0
 UP BOUND x3669 1
 LO BOUND x3670 0
 UP BOUND x3670 1
 LO BOUND x3671 0
 UP BOUND x3671 1
 LO BOUND x3672 0
 UP BOUND x3672 1
 LO BOUND x3673 0
 UP BOUND x3673 1
 LO BOUND x3674 0
 UP BOUND x3674 1
 LO BOUND x3675 0
 UP BOUND x3675 1
 LO BOUND x3676 0
 UP BOUND x3676 1
 LO BOUND x3677 0
 UP BOUND x3677 1
 LO BOUND x3678 0
 UP BOUND x3678 1
 LO BOUND x3679 0
 UP BOUND x3679 1
 LO BOUND x3680 0
 UP BOUND x3680 1
 LO BOUND x3681 0
 UP BOUND x3681 1
 LO BOUND x3682 0
 UP BOUND x3682 1
 LO BOUND x3683 0
 UP BOUND x3683 1
 LO BOUND x3684 0
 UP BOUND x3684 1
 LO BOUND x3685 0
 UP BOUND x3685 1
 LO BOUND x3686 0
 UP BOUND x3686 1
 LO BOUND x3687 0
 UP BOUND x3687 1
 LO BOUND x3688 0
 UP BOUND x3688 1
 LO BOUND x3689 0
 UP BOUND x3689 1
 LO BOUND x3690 0
 UP BOUND x3690 1
 LO BOUND x3691 0
 UP BOUND x3691 1
 LO BOUND x3692 0
 UP BOUND x3692 1
 LO BOUND x3693 0
 UP BOUND x3693 1
 LO BOUND x3694 0
 UP BOUND x3694 1
 LO BOUND x3695 0
 UP BOUND x3695 1
 LO BOUND x3696 0
 UP BOUND x3696 1
 LO BOUND x3697 0
 UP BOUND x3697 1
 LO BOUND x3698 0
 UP BOUND x3698 1
 LO BOUND x3699 0
 UP BOUND x3699 1
 LO BOUND x3700 0
 UP BOUND x3700 1
 LO BOUND x3701 0
 UP BOUND x3701 1
 LO BOUND x3702 0
 UP BOUND x3702 1
 LO BOUND x3703 0
 UP BOUND x3703 1
 LO BOUND x3704 0
 UP BOUND x3704 1
 LO BOUND x3705 0
 UP BOUND x3705 1
 LO BOUND x3706 0
 UP BOUND x3706 1
 LO BOUND x3707 0
 UP BOUND x3707 1
 LO BOUND x3708 0
 UP BOUND x3708 1
 LO BOUND x3709 0
 UP BOUND x3709 1
 LO BOUND x3710 0
 UP BOUND x3710 1
 LO BOUND x3711 0
 UP BOUND x3711 1
 LO BOUND x3712 0
 UP BOUND x3712 1
 LO BOUND x3713 0
 UP BOUND x3713 1
 LO BOUND x3714 0
 UP BOUND x3714 1
 LO BOUND x3715 0
 UP BOUND x3715 1
 LO BOUND x3716 0
 UP BOUND x3716 1
 LO BOUND x3717 0
 UP BOUND x3717 1
 LO BOUND x3718 0
 UP BOUND x3718 1
 LO BOUND x3719 0
 UP BOUND x3719 1
 LO BOUND x3720 0
 UP BOUND x3720 1
 LO BOUND x3721 0
 UP BOUND x3721 1
 LO BOUND x3722 0
 UP BOUND x3722 1
 LO BOUND x3723 0
 UP BOUND x3723 1
 LO BOUND x3724 0
 UP BOUND x3724 1
 LO BOUND x3725 0
 UP BOUND x3725 1
 LO BOUND x3726 0
 UP BOUND x3726 1
 LO BOUND x3727 0
 UP BOUND x3727 1
 LO BOUND x3728 0
 UP BOUND x3728 1
 LO BOUND x3729 0
 UP BOUND x3729 1
 LO BOUND x3730 0
 UP BOUND x3730 1
 LO BOUND x3731 0
 UP BOUND x3731 1
 LO BOUND x3732 0
 UP BOUND x3732 1
 LO BOUND x3733 0
 UP BOUND x3733 1
 LO BOUND x3734 0
 UP BOUND x3734 1
 LO BOUND x3735 0
 UP BOUND x3735 1
 LO BOUND x3736 0
 UP BOUND x3736 1
 LO BOUND x3737 0
 UP BOUND x3737 1
 LO BOUND x3738 0
 UP BOUND x3738 1
 LO BOUND x3739 0
 UP BOUND x3739 1
 LO BOUND x3740 0
 UP BOUND x3740 1
 LO BOUND x3741 0
 UP BOUND x3741 1
 LO BOUND x3742 0
 UP BOUND x3742 1
 LO BOUND x3743 0
 UP BOUND x3743 1
 LO BOUND x3744 0
 UP BOUND x3744 1
 LO BOUND x3745 0
 UP BOUND x3745 1
 LO BOUND x3746 0
 UP BOUND x3746 1
 LO BOUND x3747 0
 UP BOUND x3747 1
 LO BOUND x3748 0
 UP BOUND x3748 1
 LO BOUND x3749 0
 UP BOUND x3749 1
 LO BOUND x3750 0
 UP BOUND x3750 1
 LO BOUND x3751 0
 UP BOUND x3751 1
 LO BOUND x3752 0
 UP BOUND x3752 1
 LO BOUND x3753 0
 UP BOUND x3753 1
 LO BOUND x3754 0
 UP BOUND x3754 1
 LO BOUND x3755 0
 UP BOUND x3755 1
 LO BOUND x3756 0
 UP BOUND x3756 1
 LO BOUND x3757 0
 UP BOUND x3757 1
 LO BOUND x3758 0
 UP BOUND x3758 1
 LO BOUND x3759 0
 UP BOUND x3759 1
 LO BOUND x3760 0
 UP BOUND x3760 1
 LO BOUND x3761 0
 UP BOUND x3761 1
 LO BOUND x3762 0
 UP BOUND x3762 1
 LO BOUND x3763 0
 UP BOUND x3763 1
 LO BOUND x3764 0
 UP BOUND x3764 1
 LO BOUND x3765 0
 UP BOUND x3765 1
 LO BOUND x3766 0
 UP BOUND x3766 1
 LO BOUND x3767 0
 UP BOUND x3767 1
 LO BOUND x3768 0
 UP BOUND x3768 1
 LO BOUND x3769 0
 UP BOUND x3769 1
 LO BOUND x3770 0
 UP BOUND x3770 1
 LO BOUND x3771 0
 UP BOUND x3771 1
 LO BOUND x3772 0
 UP BOUND x3772 1
 LO BOUND x3773 0
 UP BOUND x3773 1
 LO BOUND x3774 0
 UP BOUND x3774 1
 LO BOUND x3775 0
 UP BOUND x3775 1
 LO BOUND x3776 0
 UP BOUND x3776 1
 LO BOUND x3777 0
 UP BOUND x3777 1
 LO BOUND x3778 0
 UP BOUND x3778 1
 LO BOUND x3779 0
 UP BOUND x3779 1
 LO BOUND x3780 0
 UP BOUND x3780 1
 LO BOUND x3781 0
 UP BOUND x3781 1
 LO BOUND x3782 0
 UP BOUND x3782 1
 LO BOUND x3783 0
 UP BOUND x3783 1
 LO BOUND x3784 0
 UP BOUND x3784 1
 LO BOUND x3785 0
 UP BOUND x3785 1
 LO BOUND x3786 0
 UP BOUND x3786 1
 LO BOUND x3787 0
 UP BOUND x3787 1
 LO BOUND x3788 0
 UP BOUND x3788 1
 LO BOUND x3789 0
 UP BOUND x3789 1
 LO BOUND x3790 0
 UP BOUND x3790 1
 LO BOUND x3791 0
 UP BOUND x3791 1
 LO BOUND x3792 0
 UP BOUND x3792 1
 LO BOUND x3793 0
 UP BOUND x3793 1
 LO BOUND x3794 0
 UP BOUND x3794 1
 LO BOUND x3795 0
 UP BOUND x3795 1
 LO BOUND x3796 0
 UP BOUND x3796 1
 LO BOUND x3797 0
 UP BOUND x3797 1
 LO BOUND x3798 0
 UP BOUND x3798 1
 LO BOUND x3799 0
 UP BOUND x3799 1
 LO BOUND x3800 0
 UP BOUND x3800 1
 LO BOUND x3801 0
 UP BOUND x3801 1
 LO BOUND x3802 0
 UP BOUND x3802 1
 LO BOUND x3803 0
 UP BOUND x3803 1
 LO BOUND x3804 0
 UP BOUND x3804 1
 LO BOUND x3805 0
 UP BOUND x3805 1
 LO BOUND x3806 0
 UP BOUND x3806 1
 LO BOUND x3807 0
 UP BOUND x3807 1
 LO BOUND x3808 0
 UP BOUND x3808 1
 LO BOUND x3809 0
 UP BOUND x3809 1
 LO BOUND x3810 0
 UP BOUND x3810 1
 LO BOUND x3811 0
 UP BOUND x3811 1
 LO BOUND x3812 0
 UP BOUND x3812 1
 LO BOUND x3813 0
 UP BOUND x3813 1
 LO BOUND x3814 0
 UP BOUND x3814 1
 LO BOUND x3815 0
 UP BOUND x3815 1
 LO BOUND x3816 0
 UP BOUND x3816 1
 LO BOUND x3817 0
 UP BOUND x3817 1
 LO BOUND x3818 0
 UP BOUND x3818 1
 LO BOUND x3819 0
 UP BOUND x3819 1
 LO BOUND x3820 0
 UP BOUND x3820 1
 LO BOUND x3821 0
 UP BOUND x3821 1
 LO BOUND x3822 0
 UP BOUND x3822 1
 LO BOUND x3823 0
 UP BOUND x3823 1
 LO BOUND x3824 0
 UP BOUND x3824 1
 LO BOUND x3825 0
 UP BOUND x3825 1
 LO BOUND x3826 0
 UP BOUND x3826 1
 LO BOUND x3827 0
 UP BOUND x3827 1
 LO BOUND x3828 0
 UP BOUND x3828 1
 LO BOUND x3829 0
 UP BOUND x3829 1
 LO BOUND x3830 0
 UP BOUND x3830 1
 LO BOUND x3831 0
 UP BOUND x3831 1
 LO BOUND x3832 0
 UP BOUND x3832 1
 LO BOUND x3833 0
 UP BOUND x3833 1
 LO BOUND x3834 0
 UP BOUND x3834 1
 LO BOUND x3835 0
 UP BOUND x3835 1
 LO BOUND x3836 0
 UP BOUND x3836 1
 LO BOUND x3837 0
 UP BOUND x3837 1
 LO BOUND x3838 0
 UP BOUND x3838 1
 LO BOUND x3839 0
 UP BOUND x3839 1
 LO BOUND x3840 0
 UP BOUND x3840 1
 LO BOUND x3841 0
 UP BOUND x3841 1
 LO BOUND x3842 0
 UP BOUND x3842 1
 LO BOUND x3843 0
 UP BOUND x3843 1
 LO BOUND x3844 0
 UP BOUND x3844 1
 LO BOUND x3845 0
 UP BOUND x3845 1
 LO BOUND x3846 0
 UP BOUND x3846 1
 LO BOUND x3847 0
 UP BOUND x3847 1
 LO BOUND x3848 0
 UP BOUND x3848 1
 LO BOUND x3849 0
 UP BOUND x3849 1
 LO BOUND x3850 0
 UP BOUND x3850 1
 LO BOUND x3851 0
 UP BOUND x3851 1
 LO BOUND x3852 0
 UP BOUND x3852 1
 LO BOUND x3853 0
 UP BOUND x3853 1
 LO BOUND x3854 0
 UP BOUND x3854 1
 LO BOUND x3855 0
 UP BOUND x3855 1
 LO BOUND x3856 0
 UP BOUND x3856 1
 LO BOUND x3857 0
 UP BOUND x3857 1
 LO BOUND x3858 0
 UP BOUND x3858 1
 LO BOUND x3859 0
 UP BOUND x3859 1
 LO BOUND x3860 0
 UP BOUND x3860 1
 LO BOUND x3861 0
 UP BOUND x3861 1
 LO BOUND x3862 0
 UP BOUND x3862 1
 LO BOUND x3863 0
 UP BOUND x3863 1
 LO BOUND x3864 0
 UP BOUND x3864 1
 LO BOUND x3865 0
 UP BOUND x3865 1
 LO BOUND x3866 0
 UP BOUND x3866 1
 LO BOUND x3867 0
 UP BOUND x3867 1
 LO BOUND x3868 0
 UP BOUND x3868 1
 LO BOUND x3869 0
 UP BOUND x3869 1
 LO BOUND x3870 0
 UP BOUND x3870 1
 LO BOUND x3871 0
 UP BOUND x3871 1
 LO BOUND x3872 0
 UP BOUND x3872 1
 LO BOUND x3873 0
 UP BOUND x3873 1
 LO BOUND x3874 0
 UP BOUND x3874 1
 LO BOUND x3875 0
 UP BOUND x3875 1
 LO BOUND x3876 0
 UP BOUND x3876 1
 LO BOUND x3877 0
 UP BOUND x3877 1
 LO BOUND x3878 0
 UP BOUND x3878 1
 LO BOUND x3879 0
 UP BOUND x3879 1
 LO BOUND x3880 0
 UP BOUND x3880 1
 LO BOUND x3881 0
 UP BOUND x3881 1
 LO BOUND x3882 0
 UP BOUND x3882 1
 LO BOUND x3883 0
 UP BOUND x3883 1
 LO BOUND x3884 0
 UP BOUND x3884 1
 LO BOUND x3885 0
 UP BOUND x3885 1
 LO BOUND x3886 0
 UP BOUND x3886 1
 LO BOUND x3887 0
 UP BOUND x3887 1
 LO BOUND x3888 0
 UP BOUND x3888 1
 LO BOUND x3889 0
 UP BOUND x3889 1
 LO BOUND x3890 0
 UP BOUND x3890 1
 LO BOUND x3891 0
 UP BOUND x3891 1
 LO BOUND x3892 0
 UP BOUND x3892 1
 LO BOUND x3893 0
 UP BOUND x3893 1
 LO BOUND x3894 0
 UP BOUND x3894 1
 LO BOUND x3895 0
 UP BOUND x3895 1
 LO BOUND x3896 0
 UP BOUND x3896 1
 LO BOUND x3897 0
 UP BOUND x3897 1
 LO BOUND x3898 0
 UP BOUND x3898 1
 LO BOUND x3899 0
 UP BOUND x3899 1
 LO BOUND x3900 0
 UP BOUND x3900 1
 LO BOUND x3901 0
 UP BOUND x3901 1
 LO BOUND x3902 0
 UP BOUND x3902 1
 LO BOUND x3903 0
 UP BOUND x3903 1
 LO BOUND x3904 0
 UP BOUND x3904 1
 LO BOUND x3905 0
 UP BOUND x3905 1
 LO BOUND x3906 0
 UP BOUND x3906 1
 LO BOUND x3907 0
 UP BOUND x3907 1
 LO BOUND x3908 0
 UP BOUND x3908 1
 LO BOUND x3909 0
 UP BOUND x3909 1
 LO BOUND x3910 0
 UP BOUND x3910 1
 LO BOUND x3911 0
 UP BOUND x3911 1
 LO BOUND x3912 0
 UP BOUND x3912 1
 LO BOUND x3913 0
 UP BOUND x3913 1
 LO BOUND x3914 0
 UP BOUND x3914 1
 LO BOUND x3915 0
 UP BOUND x3915 1
 LO BOUND x3916 0
 UP BOUND x3916 1
 LO BOUND x3917 0
 UP BOUND x3917 1
 LO BOUND x3918 0
 UP BOUND x3918 1
 LO BOUND x3919 0
 UP BOUND x3919 1
 LO BOUND x3920 0
 UP BOUND x3920 1
 LO BOUND x3921 0
 UP BOUND x3921 1
 LO BOUND x3922 0
 UP BOUND x3922 1
 LO BOUND x3923 0
 UP BOUND x3923 1
 LO BOUND x3924 0
 UP BOUND x3924 1
 LO BOUND x3925 0
 UP BOUND x3925 1
 LO BOUND x3926 0
 UP BOUND x3926 1
 LO BOUND x3927 0
 UP BOUND x3927 1
 LO BOUND x3928 0
 UP BOUND x3928 1
 LO BOUND x3929 0
 UP BOUND x3929 1
 LO BOUND x3930 0
 UP BOUND x3930 1
 LO BOUND x3931 0
 UP BOUND x3931 1
 LO BOUND x3932 0
 UP BOUND x3932 1
 LO BOUND x3933 0
 UP BOUND x3933 1
 LO BOUND x3934 0
 UP BOUND x3934 1
 LO BOUND x3935 0
 UP BOUND x3935 1
 LO BOUND x3936 0
 UP BOUND x3936 1
 LO BOUND x3937 0
 UP BOUND x3937 1
 LO BOUND x3938 0
 UP BOUND x3938 1
 LO BOUND x3939 0
 UP BOUND x3939 1
 LO BOUND x3940 0
 UP BOUND x3940 1
 LO BOUND x3941 0
 UP BOUND x3941 1
 LO BOUND x3942 0
 UP BOUND x3942 1
 LO BOUND x3943 0
 UP BOUND x3943 1
 LO BOUND x3944 0
 UP BOUND x3944 1
 LO BOUND x3945 0
 UP BOUND x3945 1
 LO BOUND x3946 0
 UP BOUND x3946 1
 LO BOUND x3947 0
 UP BOUND x3947 1
 LO BOUND x3948 0
 UP BOUND x3948 1
 LO BOUND x3949 0
 UP BOUND x3949 1
 LO BOUND x3950 0
 UP BOUND x3950 1
 LO BOUND x3951 0
 UP BOUND x3951 1
 LO BOUND x3952 0
 UP BOUND x3952 1
 LO BOUND x3953 0
 UP BOUND x3953 1
 LO BOUND x3954 0
 UP BOUND x3954 1
 LO BOUND x3955 0
 UP BOUND x3955 1
 LO BOUND x3956 0
 UP BOUND x3956 1
 LO BOUND x3957 0
 UP BOUND x3957 1
 LO BOUND x3958 0
 UP BOUND x3958 1
 LO BOUND x3959 0
 UP BOUND x3959 1
 LO BOUND x3960 0
 UP BOUND x3960 1
 LO BOUND x3961 0
 UP BOUND x3961 1
 LO BOUND x3962 0
 UP BOUND x3962 1
 LO BOUND x3963 0
 UP BOUND x3963 1
 LO BOUND x3964 0
 UP BOUND x3964 1
 LO BOUND x3965 0
 UP BOUND x3965 1
 LO BOUND x3966 0
 UP BOUND x3966 1
 LO BOUND x3967 0
 UP BOUND x3967 1
 LO BOUND x3968 0
 UP BOUND x3968 1
 LO BOUND x3969 0
 UP BOUND x3969 1
 LO BOUND x3970 0
 UP BOUND x3970 1
 LO BOUND x3971 0
 UP BOUND x3971 1
 LO BOUND x3972 0
 UP BOUND x3972 1
 LO BOUND x3973 0
 UP BOUND x3973 1
 LO BOUND x3974 0
 UP BOUND x3974 1
 LO BOUND x3975 0
 UP BOUND x3975 1
 LO BOUND x3976 0
 UP BOUND x3976 1
 LO BOUND x3977 0
 UP BOUND x3977 1
 LO BOUND x3978 0
 UP BOUND x3978 1
 LO BOUND x3979 0
 UP BOUND x3979 1
 LO BOUND x3980 0
 UP BOUND x3980 1
 LO BOUND x3981 0
 UP BOUND x3981 1
 LO BOUND x3982 0
 UP BOUND x3982 1
 LO BOUND x3983 0
 UP BOUND x3983 1
 LO BOUND x3984 0
 UP BOUND x3984 1
 LO BOUND x3985 0
 UP BOUND x3985 1
 LO BOUND x3986 0
 UP BOUND x3986 1
 LO BOUND x3987 0
 UP BOUND x3987 1
 LO BOUND x3988 0
 UP BOUND x3988 1
 LO BOUND x3989 0
 UP BOUND x3989 1
 LO BOUND x3990 0
 UP BOUND x3990 1
 LO BOUND x3991 0
 UP BOUND x3991 1
 LO BOUND x3992 0
 UP BOUND x3992 1
 LO BOUND x3993 0
 UP BOUND x3993 1
 LO BOUND x3994 0
 UP BOUND x3994 1
 LO BOUND x3995 0
 UP BOUND x3995 1
 LO BOUND x3996 0
 UP BOUND x3996 1
 LO BOUND x3997 0
 UP BOUND x3997 1
 LO BOUND x3998 0
 UP BOUND x3998 1
 LO BOUND x3999 0
 UP BOUND x3999 1
 LO BOUND x4000 0
 UP BOUND x4000 1
 LO BOUND x4001 0
 UP BOUND x4001 1
 LO BOUND x4002 0
 UP BOUND x4002 1
 LO BOUND x4003 0
 UP BOUND x4003 1
 LO BOUND x4004 0
 UP BOUND x4004 1
 LO BOUND x4005 0
 UP BOUND x4005 1
 LO BOUND x4006 0
 UP BOUND x4006 1
 LO BOUND x4007 0
 UP BOUND x4007 1
 LO BOUND x4008 0
 UP BOUND x4008 1
 LO BOUND x4009 0
 UP BOUND x4009 1
 LO BOUND x4010 0
 UP BOUND x4010 1
 LO BOUND x4011 0
 UP BOUND x4011 1
 LO BOUND x4012 0
 UP BOUND x4012 1
 LO BOUND x4013 0
 UP BOUND x4013 1
 LO BOUND x4014 0
 UP BOUND x4014 1
 LO BOUND x4015 0
 UP BOUND x4015 1
 LO BOUND x4016 0
 UP BOUND x4016 1
 LO BOUND x4017 0
 UP BOUND x4017 1
 LO BOUND x4018 0
 UP BOUND x4018 1
 LO BOUND x4019 0
 UP BOUND x4019 1
 LO BOUND x4020 0
 UP BOUND x4020 1
 LO BOUND x4021 0
 UP BOUND x4021 1
 LO BOUND x4022 0
 UP BOUND x4022 1
 LO BOUND x4023 0
 UP BOUND x4023 1
 LO BOUND x4024 0
 UP BOUND x4024 1
 LO BOUND x4025 0
 UP BOUND x4025 1
 LO BOUND x4026 0
 UP BOUND x4026 1
 LO BOUND x4027 0
 UP BOUND x4027 1
 LO BOUND x4028 0
 UP BOUND x4028 1
 LO BOUND x4029 0
 UP BOUND x4029 1
 LO BOUND x4030 0
 UP BOUND x4030 1
 LO BOUND x4031 0
 UP BOUND x4031 1
 LO BOUND x4032 0
 UP BOUND x4032 1
 LO BOUND x4033 0
 UP BOUND x4033 1
 LO BOUND x4034 0
 UP BOUND x4034 1
 LO BOUND x4035 0
 UP BOUND x4035 1
 LO BOUND x4036 0
 UP BOUND x4036 1
 LO BOUND x4037 0
 UP BOUND x4037 1
 LO BOUND x4038 0
 UP BOUND x4038 1
 LO BOUND x4039 0
 UP BOUND x4039 1
 LO BOUND x4040 0
 UP BOUND x4040 1
 LO BOUND x4041 0
 UP BOUND x4041 1
 LO BOUND x4042 0
 UP BOUND x4042 1
 LO BOUND x4043 0
 UP BOUND x4043 1
 LO BOUND x4044 0
 UP BOUND x4044 1
 LO BOUND x4045 0
 UP BOUND x4045 1
 LO BOUND x4046 0
 UP BOUND x4046 1
 LO BOUND x4047 0
 UP BOUND x4047 1
 LO BOUND x4048 0
 UP BOUND x4048 1
 LO BOUND x4049 0
 UP BOUND x4049 1
 LO BOUND x4050 0
 UP BOUND x4050 1
 LO BOUND x4051 0
 UP BOUND x4051 1
 LO BOUND x4052 0
 UP BOUND x4052 1
 LO BOUND x4053 0
 UP BOUND x4053 1
 LO BOUND x4054 0
 UP BOUND x4054 1
 LO BOUND x4055 0
 UP BOUND x4055 1
 LO BOUND x4056 0
 UP BOUND x4056 1
 LO BOUND x4057 0
 UP BOUND x4057 1
 LO BOUND x4058 0
 UP BOUND x4058 1
 LO BOUND x4059 0
 UP BOUND x4059 1
 LO BOUND x4060 0
 UP BOUND x4060 1
 LO BOUND x4061 0
 UP BOUND x4061 1
 LO BOUND x4062 0
 UP BOUND x4062 1
 LO BOUND x4063 0
 UP BOUND x4063 1
 LO BOUND x4064 0
 UP BOUND x4064 1
 LO BOUND x4065 0
 UP BOUND x4065 1
 LO BOUND x4066 0
 UP BOUND x4066 1
 LO BOUND x4067 0
 UP BOUND x4067 1
 LO BOUND x4068 0
 UP BOUND x4068 1
 LO BOUND x4069 0
 UP BOUND x4069 1
 LO BOUND x4070 0
 UP BOUND x4070 1
 LO BOUND x4071 0
 UP BOUND x4071 1
 LO BOUND x4072 0
 UP BOUND x4072 1
 LO BOUND x4073 0
 UP BOUND x4073 1
 LO BOUND x4074 0
 UP BOUND x4074 1
 LO BOUND x4075 0
 UP BOUND x4075 1
 LO BOUND x4076 0
 UP BOUND x4076 1
 LO BOUND x4077 0
 UP BOUND x4077 1
 LO BOUND x4078 0
 UP BOUND x4078 1
 LO BOUND x4079 0
 UP BOUND x4079 1
 LO BOUND x4080 0
 UP BOUND x4080 1
 LO BOUND x4081 0
 UP BOUND x4081 1
 LO BOUND x4082 0
 UP BOUND x4082 1
 LO BOUND x4083 0
 UP BOUND x4083 1
 LO BOUND x4084 0
 UP BOUND x4084 1
 LO BOUND x4085 0
 UP BOUND x4085 1
 LO BOUND x4086 0
 UP BOUND x4086 1
 LO BOUND x4087 0
 UP BOUND x4087 1
 LO BOUND x4088 0
 UP BOUND x4088 1
 LO BOUND x4089 0
 UP BOUND x4089 1
 LO BOUND x4090 0
 UP BOUND x4090 1
 LO BOUND x4091 0
 UP BOUND x4091 1
 LO BOUND x4092 0
 UP BOUND x4092 1
 LO BOUND x4093 0
 UP BOUND x4093 1
 LO BOUND x4094 0
 UP BOUND x4094 1
 LO BOUND x4095 0
 UP BOUND x4095 1
 LO BOUND x4096 0
 UP BOUND x4096 1
 LO BOUND x4097 0
 UP BOUND x4097 1
 LO BOUND x4098 0
 UP BOUND x4098 1
 LO BOUND x4099 0
 UP BOUND x4099 1
 LO BOUND x4100 0
 UP BOUND x4100 1
 LO BOUND x4101 0
 UP BOUND x4101 1
 LO BOUND x4102 0
 UP BOUND x4102 1
 LO BOUND x4103 0
 UP BOUND x4103 1
 LO BOUND x4104 0
 UP BOUND x4104 1
 LO BOUND x4105 0
 UP BOUND x4105 1
 LO BOUND x4106 0
 UP BOUND x4106 1
 LO BOUND x4107 0
 UP BOUND x4107 1
 LO BOUND x4108 0
 UP BOUND x4108 1
 LO BOUND x4109 0
 UP BOUND x4109 1
 LO BOUND x4110 0
 UP BOUND x4110 1
 LO BOUND x4111 0
 UP BOUND x4111 1
 LO BOUND x4112 0
 UP BOUND x4112 1
 LO BOUND x4113 0
 UP BOUND x4113 1
 LO BOUND x4114 0
 UP BOUND x4114 1
 LO BOUND x4115 0
 UP BOUND x4115 1
 LO BOUND x4116 0
 UP BOUND x4116 1
 LO BOUND x4117 0
 UP BOUND x4117 1
 LO BOUND x4118 0
 UP BOUND x4118 1
 LO BOUND x4119 0
 UP BOUND x4119 1
 LO BOUND x4120 0
 UP BOUND x4120 1
 LO BOUND x4121 0
 UP BOUND x4121 1
 LO BOUND x4122 0
 UP BOUND x4122 1
 LO BOUND x4123 0
 UP BOUND x4123 1
 LO BOUND x4124 0
 UP BOUND x4124 1
 LO BOUND x4125 0
 UP BOUND x4125 1
 LO BOUND x4126 0
 UP BOUND x4126 1
 LO BOUND x4127 0
 UP BOUND x4127 1
 LO BOUND x4128 0
 UP BOUND x4128 1
 LO BOUND x4129 0
 UP BOUND x4129 1
 LO BOUND x4130 0
 UP BOUND x4130 1
 LO BOUND x4131 0
 UP BOUND x4131 1
 LO BOUND x4132 0
 UP BOUND x4132 1
 LO BOUND x4133 0
 UP BOUND x4133 1
 LO BOUND x4134 0
 UP BOUND x4134 1
 LO BOUND x4135 0
 UP BOUND x4135 1
 LO BOUND x4136 0
 UP BOUND x4136 1
 LO BOUND x4137 0
 UP BOUND x4137 1
 LO BOUND x4138 0
 UP BOUND x4138 1
 LO BOUND x4139 0
 UP BOUND x4139 1
 LO BOUND x4140 0
 UP BOUND x4140 1
 LO BOUND x4141 0
 UP BOUND x4141 1
 LO BOUND x4142 0
 UP BOUND x4142 1
 LO BOUND x4143 0
 UP BOUND x4143 1
 LO BOUND x4144 0
 UP BOUND x4144 1
 LO BOUND x4145 0
 UP BOUND x4145 1
 LO BOUND x4146 0
 UP BOUND x4146 1
 LO BOUND x4147 0
 UP BOUND x4147 1
 LO BOUND x4148 0
 UP BOUND x4148 1
 LO BOUND x4149 0
 UP BOUND x4149 1
 LO BOUND x4150 0
 UP BOUND x4150 1
 LO BOUND x4151 0
 UP BOUND x4151 1
 LO BOUND x4152 0
 UP BOUND x4152 1
 LO BOUND x4153 0
 UP BOUND x4153 1
 LO BOUND x4154 0
 UP BOUND x4154 1
 LO BOUND x4155 0
 UP BOUND x4155 1
 LO BOUND x4156 0
 UP BOUND x4156 1
 LO BOUND x4157 0
 UP BOUND x4157 1
 LO BOUND x4158 0
 UP BOUND x4158 1
 LO BOUND x4159 0
 UP BOUND x4159 1
 LO BOUND x4160 0
 UP BOUND x4160 1
 LO BOUND x4161 0
 UP BOUND x4161 1
 LO BOUND x4162 0
 UP BOUND x4162 1
 LO BOUND x4163 0
 UP BOUND x4163 1
 LO BOUND x4164 0
 UP BOUND x4164 1
 LO BOUND x4165 0
 UP BOUND x4165 1
 LO BOUND x4166 0
 UP BOUND x4166 1
 LO BOUND x4167 0
 UP BOUND x4167 1
 LO BOUND x4168 0
 UP BOUND x4168 1
 LO BOUND x4169 0
 UP BOUND x4169 1
 LO BOUND x4170 0
 UP BOUND x4170 1
 LO BOUND x4171 0
 UP BOUND x4171 1
 LO BOUND x4172 0
 UP BOUND x4172 1
 LO BOUND x4173 0
 UP BOUND x4173 1
 LO BOUND x4174 0
 UP BOUND x4174 1
 LO BOUND x4175 0
 UP BOUND x4175 1
 LO BOUND x4176 0
 UP BOUND x4176 1
 LO BOUND x4177 0
 UP BOUND x4177 1
 LO BOUND x4178 0
 UP BOUND x4178 1
 LO BOUND x4179 0
 UP BOUND x4179 1
 LO BOUND x4180 0
 UP BOUND x4180 1
 LO BOUND x4181 0
 UP BOUND x4181 1
 LO BOUND x4182 0
 UP BOUND x4182 1
 LO BOUND x4183 0
 UP BOUND x4183 1
 LO BOUND x4184 0
 UP BOUND x4184 1
 LO BOUND x4185 0
 UP BOUND x4185 1
 LO BOUND x4186 0
 UP BOUND x4186 1
 LO BOUND x4187 0
 UP BOUND x4187 1
 LO BOUND x4188 0
 UP BOUND x4188 1
 LO BOUND x4189 0
 UP BOUND x4189 1
 LO BOUND x4190 0
 UP BOUND x4190 1
 LO BOUND x4191 0
 UP BOUND x4191 1
 LO BOUND x4192 0
 UP BOUND x4192 1
 LO BOUND x4193 0
 UP BOUND x4193 1
 LO BOUND x4194 0
 UP BOUND x4194 1
 LO BOUND x4195 0
 UP BOUND x4195 1
 LO BOUND x4196 0
 UP BOUND x4196 1
 LO BOUND x4197 0
 UP BOUND x4197 1
 LO BOUND x4198 0
 UP BOUND x4198 1
 LO BOUND x4199 0
 UP BOUND x4199 1
 LO BOUND x4200 0
 UP BOUND x4200 1
 LO BOUND x4201 0
 UP BOUND x4201 1
 LO BOUND x4202 0
 UP BOUND x4202 1
 LO BOUND x4203 0
 UP BOUND x4203 1
 LO BOUND x4204 0
 UP BOUND x4204 1
 LO BOUND x4205 0
 UP BOUND x4205 1
 LO BOUND x4206 0
 UP BOUND x4206 1
 LO BOUND x4207 0
 UP BOUND x4207 1
 LO BOUND x4208 0
 UP BOUND x4208 1
 LO BOUND x4209 0
 UP BOUND x4209 1
 LO BOUND x4210 0
 UP BOUND x4210 1
 LO BOUND x4211 0
 UP BOUND x4211 1
 LO BOUND x4212 0
 UP BOUND x4212 1
 LO BOUND x4213 0
 UP BOUND x4213 1
 LO BOUND x4214 0
 UP BOUND x4214 1
 LO BOUND x4215 0
 UP BOUND x4215 1
 LO BOUND x4216 0
 UP BOUND x4216 1
 LO BOUND x4217 0
 UP BOUND x4217 1
 LO BOUND x4218 0
 UP BOUND x4218 1
 LO BOUND x4219 0
 UP BOUND x4219 1
 LO BOUND x4220 0
 UP BOUND x4220 1
 LO BOUND x4221 0
 UP BOUND x4221 1
 LO BOUND x4222 0
 UP BOUND x4222 1
 LO BOUND x4223 0
 UP BOUND x4223 1
 LO BOUND x4224 0
 UP BOUND x4224 1
 LO BOUND x4225 0
 UP BOUND x4225 1
 LO BOUND x4226 0
 UP BOUND x4226 1
 LO BOUND x4227 0
 UP BOUND x4227 1
 LO BOUND x4228 0
 UP BOUND x4228 1
 LO BOUND x4229 0
 UP BOUND x4229 1
 LO BOUND x4230 0
 UP BOUND x4230 1
 LO BOUND x4231 0
 UP BOUND x4231 1
 LO BOUND x4232 0
 UP BOUND x4232 1
 LO BOUND x4233 0
 UP BOUND x4233 1
 LO BOUND x4234 0
 UP BOUND x4234 1
 LO BOUND x4235 0
 UP BOUND x4235 1
 LO BOUND x4236 0
 UP BOUND x4236 1
 LO BOUND x4237 0
 UP BOUND x4237 1
 LO BOUND x4238 0
 UP BOUND x4238 1
 LO BOUND x4239 0
 UP BOUND x4239 1
 LO BOUND x4240 0
 UP BOUND x4240 1
 LO BOUND x4241 0
 UP BOUND x4241 1
 LO BOUND x4242 0
 UP BOUND x4242 1
 LO BOUND x4243 0
 UP BOUND x4243 1
 LO BOUND x4244 0
 UP BOUND x4244 1
 LO BOUND x4245 0
 UP BOUND x4245 1
 LO BOUND x4246 0
 UP BOUND x4246 1
 LO BOUND x4247 0
 UP BOUND x4247 1
 LO BOUND x4248 0
 UP BOUND x4248 1
 LO BOUND x4249 0
 UP BOUND x4249 1
 LO BOUND x4250 0
 UP BOUND x4250 1
 LO BOUND x4251 0
 UP BOUND x4251 1
 LO BOUND x4252 0
 UP BOUND x4252 1
 LO BOUND x4253 0
 UP BOUND x4253 1
 LO BOUND x4254 0
 UP BOUND x4254 1
 LO BOUND x4255 0
 UP BOUND x4255 1
 LO BOUND x4256 0
 UP BOUND x4256 1
 LO BOUND x4257 0
 UP BOUND x4257 1
 LO BOUND x4258 0
 UP BOUND x4258 1
 LO BOUND x4259 0
 UP BOUND x4259 1
 LO BOUND x4260 0
 UP BOUND x4260 1
 LO BOUND x4261 0
 UP BOUND x4261 1
 LO BOUND x4262 0
 UP BOUND x4262 1
 LO BOUND x4263 0
 UP BOUND x4263 1
 LO BOUND x4264 0
 UP BOUND x4264 1
 LO BOUND x4265 0
 UP BOUND x4265 1
 LO BOUND x4266 0
 UP BOUND x4266 1
 LO BOUND x4267 0
 UP BOUND x4267 1
 LO BOUND x4268 0
 UP BOUND x4268 1
 LO BOUND x4269 0
 UP BOUND x4269 1
 LO BOUND x4270 0
 UP BOUND x4270 1
 LO BOUND x4271 0
 UP BOUND x4271 1
 LO BOUND x4272 0
 UP BOUND x4272 1
 LO BOUND x4273 0
 UP BOUND x4273 1
 LO BOUND x4274 0
 UP BOUND x4274 1
 LO BOUND x4275 0
 UP BOUND x4275 1
 LO BOUND x4276 0
 UP BOUND x4276 1
 LO BOUND x4277 0
 UP BOUND x4277 1
 LO BOUND x4278 0
 UP BOUND x4278 1
 LO BOUND x4279 0
 UP BOUND x4279 1
 LO BOUND x4280 0
 UP BOUND x4280 1
 LO BOUND x4281 0
 UP BOUND x4281 1
 LO BOUND x4282 0
 UP BOUND x4282 1
 LO BOUND x4283 0
 UP BOUND x4283 1
 LO BOUND x4284 0
 UP BOUND x4284 1
 LO BOUND x4285 0
 UP BOUND x4285 1
 LO BOUND x4286 0
 UP BOUND x4286 1
 LO BOUND x4287 0
 UP BOUND x4287 1
 LO BOUND x4288 0
 UP BOUND x4288 1
 LO BOUND x4289 0
 UP BOUND x4289 1
 LO BOUND x4290 0
 UP BOUND x4290 1
 LO BOUND x4291 0
 UP BOUND x4291 1
 LO BOUND x4292 0
 UP BOUND x4292 1
 LO BOUND x4293 0
 UP BOUND x4293 1
 LO BOUND x4294 0
 UP BOUND x4294 1
 LO BOUND x4295 0
 UP BOUND x4295 1
 LO BOUND x4296 0
 UP BOUND x4296 1
 LO BOUND x4297 0
 UP BOUND x4297 1
 LO BOUND x4298 0
 UP BOUND x4298 1
 LO BOUND x4299 0
 UP BOUND x4299 1
 LO BOUND x4300 0
 UP BOUND x4300 1
 LO BOUND x4301 0
 UP BOUND x4301 1
 LO BOUND x4302 0
 UP BOUND x4302 1
 LO BOUND x4303 0
 UP BOUND x4303 1
 LO BOUND x4304 0
 UP BOUND x4304 1
 LO BOUND x4305 0
 UP BOUND x4305 1
 LO BOUND x4306 0
 UP BOUND x4306 1
 LO BOUND x4307 0
 UP BOUND x4307 1
 LO BOUND x4308 0
 UP BOUND x4308 1
 LO BOUND x4309 0
 UP BOUND x4309 1
 LO BOUND x4310 0
 UP BOUND x4310 1
 LO BOUND x4311 0
 UP BOUND x4311 1
 LO BOUND x4312 0
 UP BOUND x4312 1
 LO BOUND x4313 0
 UP BOUND x4313 1
 LO BOUND x4314 0
 UP BOUND x4314 1
 LO BOUND x4315 0
 UP BOUND x4315 1
 LO BOUND x4316 0
 UP BOUND x4316 1
 LO BOUND x4317 0
 UP BOUND x4317 1
 LO BOUND x4318 0
 UP BOUND x4318 1
 LO BOUND x4319 0
 UP BOUND x4319 1
 LO BOUND x4320 0
 UP BOUND x4320 1
 LO BOUND x4321 0
 UP BOUND x4321 1
 LO BOUND x4322 0
 UP BOUND x4322 1
 LO BOUND x4323 0
 UP BOUND x4323 1
 LO BOUND x4324 0
 UP BOUND x4324 1
 LO BOUND x4325 0
 UP BOUND x4325 1
 LO BOUND x4326 0
 UP BOUND x4326 1
 LO BOUND x4327 0
 UP BOUND x4327 1
 LO BOUND x4328 0
 UP BOUND x4328 1
 LO BOUND x4329 0
 UP BOUND x4329 1
 LO BOUND x4330 0
 UP BOUND x4330 1
 LO BOUND x4331 0
 UP BOUND x4331 1
 LO BOUND x4332 0
 UP BOUND x4332 1
 LO BOUND x4333 0
 UP BOUND x4333 1
 LO BOUND x4334 0
 UP BOUND x4334 1
 LO BOUND x4335 0
 UP BOUND x4335 1
 LO BOUND x4336 0
 UP BOUND x4336 1
 LO BOUND x4337 0
 UP BOUND x4337 1
 LO BOUND x4338 0
 UP BOUND x4338 1
 LO BOUND x4339 0
 UP BOUND x4339 1
 LO BOUND x4340 0
 UP BOUND x4340 1
 LO BOUND x4341 0
 UP BOUND x4341 1
 LO BOUND x4342 0
 UP BOUND x4342 1
 LO BOUND x4343 0
 UP BOUND x4343 1
 LO BOUND x4344 0
 UP BOUND x4344 1
 LO BOUND x4345 0
 UP BOUND x4345 1
 LO BOUND x4346 0
 UP BOUND x4346 1
 LO BOUND x4347 0
 UP BOUND x4347 1
 LO BOUND x4348 0
 UP BOUND x4348 1
 LO BOUND x4349 0
 UP BOUND x4349 1
 LO BOUND x4350 0
 UP BOUND x4350 1
 LO BOUND x4351 0
 UP BOUND x4351 1
 LO BOUND x4352 0
 UP BOUND x4352 1
 LO BOUND x4353 0
 UP BOUND x4353 1
 LO BOUND x4354 0
 UP BOUND x4354 1
 LO BOUND x4355 0
 UP BOUND x4355 1
 LO BOUND x4356 0
 UP BOUND x4356 1
 LO BOUND x4357 0
 UP BOUND x4357 1
 LO BOUND x4358 0
 UP BOUND x4358 1
 LO BOUND x4359 0
 UP BOUND x4359 1
 LO BOUND x4360 0
 UP BOUND x4360 1
 LO BOUND x4361 0
 UP BOUND x4361 1
 LO BOUND x4362 0
 UP BOUND x4362 1
 LO BOUND x4363 0
 UP BOUND x4363 1
 LO BOUND x4364 0
 UP BOUND x4364 1
 LO BOUND x4365 0
 UP BOUND x4365 1
 LO BOUND x4366 0
 UP BOUND x4366 1
 LO BOUND x4367 0
 UP BOUND x4367 1
 LO BOUND x4368 0
 UP BOUND x4368 1
 LO BOUND x4369 0
 UP BOUND x4369 1
 LO BOUND x4370 0
 UP BOUND x4370 1
 LO BOUND x4371 0
 UP BOUND x4371 1
 LO BOUND x4372 0
 UP BOUND x4372 1
 LO BOUND x4373 0
 UP BOUND x4373 1
 LO BOUND x4374 0
 UP BOUND x4374 1
 LO BOUND x4375 0
 UP BOUND x4375 1
 LO BOUND x4376 0
 UP BOUND x4376 1
 LO BOUND x4377 0
 UP BOUND x4377 1
 LO BOUND x4378 0
 UP BOUND x4378 1
 LO BOUND x4379 0
 UP BOUND x4379 1
 LO BOUND x4380 0
 UP BOUND x4380 1
 LO BOUND x4381 0
 UP BOUND x4381 1
 LO BOUND x4382 0
 UP BOUND x4382 1
 LO BOUND x4383 0
 UP BOUND x4383 1
 LO BOUND x4384 0
 UP BOUND x4384 1
 LO BOUND x4385 0
 UP BOUND x4385 1
 LO BOUND x4386 0
 UP BOUND x4386 1
 LO BOUND x4387 0
 UP BOUND x4387 1
 LO BOUND x4388 0
 UP BOUND x4388 1
 LO BOUND x4389 0
 UP BOUND x4389 1
 LO BOUND x4390 0
 UP BOUND x4390 1
 LO BOUND x4391 0
 UP BOUND x4391 1
 LO BOUND x4392 0
 UP BOUND x4392 1
 LO BOUND x4393 0
 UP BOUND x4393 1
 LO BOUND x4394 0
 UP BOUND x4394 1
 LO BOUND x4395 0
 UP BOUND x4395 1
 LO BOUND x4396 0
 UP BOUND x4396 1
 LO BOUND x4397 0
 UP BOUND x4397 1
 LO BOUND x4398 0
 UP BOUND x4398 1
 LO BOUND x4399 0
 UP BOUND x4399 1
 LO BOUND x4400 0
 UP BOUND x4400 1
 LO BOUND x4401 0
 UP BOUND x4401 1
 LO BOUND x4402 0
 UP BOUND x4402 1
 LO BOUND x4403 0
 UP BOUND x4403 1
 LO BOUND x4404 0
 UP BOUND x4404 1
 LO BOUND x4405 0
 UP BOUND x4405 1
 LO BOUND x4406 0
 UP BOUND x4406 1
 LO BOUND x4407 0
 UP BOUND x4407 1
 LO BOUND x4408 0
 UP BOUND x4408 1
 LO BOUND x4409 0
 UP BOUND x4409 1
 LO BOUND x4410 0
 UP BOUND x4410 1
 LO BOUND x4411 0
 UP BOUND x4411 1
 LO BOUND x4412 0
 UP BOUND x4412 1
 LO BOUND x4413 0
 UP BOUND x4413 1
 LO BOUND x4414 0
 UP BOUND x4414 1
 LO BOUND x4415 0
 UP BOUND x4415 1
 LO BOUND x4416 0
 UP BOUND x4416 1
 LO BOUND x4417 0
 UP BOUND x4417 1
 LO BOUND x4418 0
 UP BOUND x4418 1
 LO BOUND x4419 0
 UP BOUND x4419 1
 LO BOUND x4420 0
 UP BOUND x4420 1
 LO BOUND x4421 0
 UP BOUND x4421 1
 LO BOUND x4422 0
 UP BOUND x4422 1
 LO BOUND x4423 0
 UP BOUND x4423 1
 LO BOUND x4424 0
 UP BOUND x4424 1
 LO BOUND x4425 0
 UP BOUND x4425 1
 LO BOUND x4426 0
 UP BOUND x4426 1
 LO BOUND x4427 0
 UP BOUND x4427 1
 LO BOUND x4428 0
 UP BOUND x4428 1
 LO BOUND x4429 0
 UP BOUND x4429 1
 LO BOUND x4430 0
 UP BOUND x4430 1
 LO BOUND x4431 0
 UP BOUND x4431 1
 LO BOUND x4432 0
 UP BOUND x4432 1
 LO BOUND x4433 0
 UP BOUND x4433 1
 LO BOUND x4434 0
 UP BOUND x4434 1
 LO BOUND x4435 0
 UP BOUND x4435 1
 LO BOUND x4436 0
 UP BOUND x4436 1
 LO BOUND x4437 0
 UP BOUND x4437 1
 LO BOUND x4438 0
 UP BOUND x4438 1
 LO BOUND x4439 0
 UP BOUND x4439 1
 LO BOUND x4440 0
 UP BOUND x4440 1
 LO BOUND x4441 0
 UP BOUND x4441 1
 LO BOUND x4442 0
 UP BOUND x4442 1
 LO BOUND x4443 0
 UP BOUND x4443 1
 LO BOUND x4444 0
 UP BOUND x4444 1
 LO BOUND x4445 0
 UP BOUND x4445 1
 LO BOUND x4446 0
 UP BOUND x4446 1
 LO BOUND x4447 0
 UP BOUND x4447 1
 LO BOUND x4448 0
 UP BOUND x4448 1
 LO BOUND x4449 0
 UP BOUND x4449 1
 LO BOUND x4450 0
 UP BOUND x4450 1
 LO BOUND x4451 0
 UP BOUND x4451 1
 LO BOUND x4452 0
 UP BOUND x4452 1
 LO BOUND x4453 0
 UP BOUND x4453 1
 LO BOUND x4454 0
 UP BOUND x4454 1
 LO BOUND x4455 0
 UP BOUND x4455 1
 LO BOUND x4456 0
 UP BOUND x4456 1
 LO BOUND x4457 0
 UP BOUND x4457 1
 LO BOUND x4458 0
 UP BOUND x4458 1
 LO BOUND x4459 0
 UP BOUND x4459 1
 LO BOUND x4460 0
 UP BOUND x4460 1
 LO BOUND x4461 0
 UP BOUND x4461 1
 LO BOUND x4462 0
 UP BOUND x4462 1
 LO BOUND x4463 0
 UP BOUND x4463 1
 LO BOUND x4464 0
 UP BOUND x4464 1
 LO BOUND x4465 0
 UP BOUND x4465 1
 LO BOUND x4466 0
 UP BOUND x4466 1
 LO BOUND x4467 0
 UP BOUND x4467 1
 LO BOUND x4468 0
 UP BOUND x4468 1
 LO BOUND x4469 0
 UP BOUND x4469 1
 LO BOUND x4470 0
 UP BOUND x4470 1
 LO BOUND x4471 0
 UP BOUND x4471 1
 LO BOUND x4472 0
 UP BOUND x4472 1
 LO BOUND x4473 0
 UP BOUND x4473 1
 LO BOUND x4474 0
 UP BOUND x4474 1
 LO BOUND x4475 0
 UP BOUND x4475 1
 LO BOUND x4476 0
 UP BOUND x4476 1
 LO BOUND x4477 0
 UP BOUND x4477 1
 LO BOUND x4478 0
 UP BOUND x4478 1
 LO BOUND x4479 0
 UP BOUND x4479 1
 LO BOUND x4480 0
 UP BOUND x4480 1
 LO BOUND x4481 0
 UP BOUND x4481 1
 LO BOUND x4482 0
 UP BOUND x4482 1
 LO BOUND x4483 0
 UP BOUND x4483 1
 LO BOUND x4484 0
 UP BOUND x4484 1
 LO BOUND x4485 0
 UP BOUND x4485 1
 LO BOUND x4486 0
 UP BOUND x4486 1
 LO BOUND x4487 0
 UP BOUND x4487 1
 LO BOUND x4488 0
 UP BOUND x4488 1
 LO BOUND x4489 0
 UP BOUND x4489 1
 LO BOUND x4490 0
 UP BOUND x4490 1
 LO BOUND x4491 0
 UP BOUND x4491 1
 LO BOUND x4492 0
 UP BOUND x4492 1
 LO BOUND x4493 0
 UP BOUND x4493 1
 LO BOUND x4494 0
 UP BOUND x4494 1
 LO BOUND x4495 0
 UP BOUND x4495 1
 LO BOUND x4496 0
 UP BOUND x4496 1
 LO BOUND x4497 0
 UP BOUND x4497 1
 LO BOUND x4498 0
 UP BOUND x4498 1
 LO BOUND x4499 0
 UP BOUND x4499 1
 LO BOUND x4500 0
 UP BOUND x4500 1
 LO BOUND x4501 0
 UP BOUND x4501 1
 LO BOUND x4502 0
 UP BOUND x4502 1
 LO BOUND x4503 0
 UP BOUND x4503 1
 LO BOUND x4504 0
 UP BOUND x4504 1
 LO BOUND x4505 0
 UP BOUND x4505 1
 LO BOUND x4506 0
 UP BOUND x4506 1
 LO BOUND x4507 0
 UP BOUND x4507 1
 LO BOUND x4508 0
 UP BOUND x4508 1
 LO BOUND x4509 0
 UP BOUND x4509 1
 LO BOUND x4510 0
 UP BOUND x4510 1
 LO BOUND x4511 0
 UP BOUND x4511 1
 LO BOUND x4512 0
 UP BOUND x4512 1
 LO BOUND x4513 0
 UP BOUND x4513 1
 LO BOUND x4514 0
 UP BOUND x4514 1
 LO BOUND x4515 0
 UP BOUND x4515 1
 LO BOUND x4516 0
 UP BOUND x4516 1
 LO BOUND x4517 0
 UP BOUND x4517 1
 LO BOUND x4518 0
 UP BOUND x4518 1
 LO BOUND x4519 0
 UP BOUND x4519 1
 LO BOUND x4520 0
 UP BOUND x4520 1
 LO BOUND x4521 0
 UP BOUND x4521 1
 LO BOUND x4522 0
 UP BOUND x4522 1
 LO BOUND x4523 0
 UP BOUND x4523 1
 LO BOUND x4524 0
 UP BOUND x4524 1
 LO BOUND x4525 0
 UP BOUND x4525 1
 LO BOUND x4526 0
 UP BOUND x4526 1
 LO BOUND x4527 0
 UP BOUND x4527 1
 LO BOUND x4528 0
 UP BOUND x4528 1
 LO BOUND x4529 0
 UP BOUND x4529 1
 LO BOUND x4530 0
 UP BOUND x4530 1
 LO BOUND x4531 0
 UP BOUND x4531 1
 LO BOUND x4532 0
 UP BOUND x4532 1
 LO BOUND x4533 0
 UP BOUND x4533 1
 LO BOUND x4534 0
 UP BOUND x4534 1
 LO BOUND x4535 0
 UP BOUND x4535 1
 LO BOUND x4536 0
 UP BOUND x4536 1
 LO BOUND x4537 0
 UP BOUND x4537 1
 LO BOUND x4538 0
 UP BOUND x4538 1
 LO BOUND x4539 0
 UP BOUND x4539 1
 LO BOUND x4540 0
 UP BOUND x4540 1
 LO BOUND x4541 0
 UP BOUND x4541 1
 LO BOUND x4542 0
 UP BOUND x4542 1
 LO BOUND x4543 0
 UP BOUND x4543 1
 LO BOUND x4544 0
 UP BOUND x4544 1
 LO BOUND x4545 0
 UP BOUND x4545 1
 LO BOUND x4546 0
 UP BOUND x4546 1
 LO BOUND x4547 0
 UP BOUND x4547 1
 LO BOUND x4548 0
 UP BOUND x4548 1
 LO BOUND x4549 0
 UP BOUND x4549 1
 LO BOUND x4550 0
 UP BOUND x4550 1
 LO BOUND x4551 0
 UP BOUND x4551 1
 LO BOUND x4552 0
 UP BOUND x4552 1
 LO BOUND x4553 0
 UP BOUND x4553 1
 LO BOUND x4554 0
 UP BOUND x4554 1
 LO BOUND x4555 0
 UP BOUND x4555 1
 LO BOUND x4556 0
 UP BOUND x4556 1
 LO BOUND x4557 0
 UP BOUND x4557 1
 LO BOUND x4558 0
 UP BOUND x4558 1
 LO BOUND x4559 0
 UP BOUND x4559 1
 LO BOUND x4560 0
 UP BOUND x4560 1
 LO BOUND x4561 0
 UP BOUND x4561 1
 LO BOUND x4562 0
 UP BOUND x4562 1
 LO BOUND x4563 0
 UP BOUND x4563 1
 LO BOUND x4564 0
 UP BOUND x4564 1
 LO BOUND x4565 0
 UP BOUND x4565 1
 LO BOUND x4566 0
 UP BOUND x4566 1
 LO BOUND x4567 0
 UP BOUND x4567 1
 LO BOUND x4568 0
 UP BOUND x4568 1
 LO BOUND x4569 0
 UP BOUND x4569 1
 LO BOUND x4570 0
 UP BOUND x4570 1
 LO BOUND x4571 0
 UP BOUND x4571 1
 LO BOUND x4572 0
 UP BOUND x4572 1
 LO BOUND x4573 0
 UP BOUND x4573 1
 LO BOUND x4574 0
 UP BOUND x4574 1
 LO BOUND x4575 0
 UP BOUND x4575 1
 LO BOUND x4576 0
 UP BOUND x4576 1
 LO BOUND x4577 0
 UP BOUND x4577 1
 LO BOUND x4578 0
 UP BOUND x4578 1
 LO BOUND x4579 0
 UP BOUND x4579 1
 LO BOUND x4580 0
 UP BOUND x4580 1
 LO BOUND x4581 0
 UP BOUND x4581 1
 LO BOUND x4582 0
 UP BOUND x4582 1
 LO BOUND x4583 0
 UP BOUND x4583 1
 LO BOUND x4584 0
 UP BOUND x4584 1
 LO BOUND x4585 0
 UP BOUND x4585 1
 LO BOUND x4586 0
 UP BOUND x4586 1
 LO BOUND x4587 0
 UP BOUND x4587 1
 LO BOUND x4588 0
 UP BOUND x4588 1
 LO BOUND x4589 0
 UP BOUND x4589 1
 LO BOUND x4590 0
 UP BOUND x4590 1
 LO BOUND x4591 0
 UP BOUND x4591 1
 LO BOUND x4592 0
 UP BOUND x4592 1
 LO BOUND x4593 0
 UP BOUND x4593 1
 LO BOUND x4594 0
 UP BOUND x4594 1
 LO BOUND x4595 0
 UP BOUND x4595 1
 LO BOUND x4596 0
 UP BOUND x4596 1
 LO BOUND x4597 0
 UP BOUND x4597 1
 LO BOUND x4598 0
 UP BOUND x4598 1
 LO BOUND x4599 0
 UP BOUND x4599 1
 LO BOUND x4600 0
 UP BOUND x4600 1
 LO BOUND x4601 0
 UP BOUND x4601 1
 LO BOUND x4602 0
 UP BOUND x4602 1
 LO BOUND x4603 0
 UP BOUND x4603 1
 LO BOUND x4604 0
 UP BOUND x4604 1
 LO BOUND x4605 0
 UP BOUND x4605 1
 LO BOUND x4606 0
 UP BOUND x4606 1
 LO BOUND x4607 0
 UP BOUND x4607 1
 LO BOUND x4608 0
 UP BOUND x4608 1
 LO BOUND x4609 0
 UP BOUND x4609 1
 LO BOUND x4610 0
 UP BOUND x4610 1
 LO BOUND x4611 0
 UP BOUND x4611 1
 LO BOUND x4612 0
 UP BOUND x4612 1
 LO BOUND x4613 0
 UP BOUND x4613 1
 LO BOUND x4614 0
 UP BOUND x4614 1
 LO BOUND x4615 0
 UP BOUND x4615 1
 LO BOUND x4616 0
 UP BOUND x4616 1
 LO BOUND x4617 0
 UP BOUND x4617 1
 LO BOUND x4618 0
 UP BOUND x4618 1
 LO BOUND x4619 0
 UP BOUND x4619 1
 LO BOUND x4620 0
 UP BOUND x4620 1
 LO BOUND x4621 0
 UP BOUND x4621 1
 LO BOUND x4622 0
 UP BOUND x4622 1
 LO BOUND x4623 0
 UP BOUND x4623 1
 LO BOUND x4624 0
 UP BOUND x4624 1
 LO BOUND x4625 0
 UP BOUND x4625 1
 LO BOUND x4626 0
 UP BOUND x4626 1
 LO BOUND x4627 0
 UP BOUND x4627 1
 LO BOUND x4628 0
 UP BOUND x4628 1
 LO BOUND x4629 0
 UP BOUND x4629 1
 LO BOUND x4630 0
 UP BOUND x4630 1
 LO BOUND x4631 0
 UP BOUND x4631 1
 LO BOUND x4632 0
 UP BOUND x4632 1
 LO BOUND x4633 0
 UP BOUND x4633 1
 LO BOUND x4634 0
 UP BOUND x4634 1
 LO BOUND x4635 0
 UP BOUND x4635 1
 LO BOUND x4636 0
 UP BOUND x4636 1
 LO BOUND x4637 0
 UP BOUND x4637 1
 LO BOUND x4638 0
 UP BOUND x4638 1
 LO BOUND x4639 0
 UP BOUND x4639 1
 LO BOUND x4640 0
 UP BOUND x4640 1
 LO BOUND x4641 0
 UP BOUND x4641 1
 LO BOUND x4642 0
 UP BOUND x4642 1
 LO BOUND x4643 0
 UP BOUND x4643 1
 LO BOUND x4644 0
 UP BOUND x4644 1
 LO BOUND x4645 0
 UP BOUND x4645 1
 LO BOUND x4646 0
 UP BOUND x4646 1
 LO BOUND x4647 0
 UP BOUND x4647 1
 LO BOUND x4648 0
 UP BOUND x4648 1
 LO BOUND x4649 0
 UP BOUND x4649 1
 LO BOUND x4650 0
 UP BOUND x4650 1
 LO BOUND x4651 0
 UP BOUND x4651 1
 LO BOUND x4652 0
 UP BOUND x4652 1
 LO BOUND x4653 0
 UP BOUND x4653 1
 LO BOUND x4654 0
 UP BOUND x4654 1
 LO BOUND x4655 0
 UP BOUND x4655 1
 LO BOUND x4656 0
 UP BOUND x4656 1
 LO BOUND x4657 0
 UP BOUND x4657 1
 LO BOUND x4658 0
 UP BOUND x4658 1
 LO BOUND x4659 0
 UP BOUND x4659 1
 LO BOUND x4660 0
 UP BOUND x4660 1
 LO BOUND x4661 0
 UP BOUND x4661 1
 LO BOUND x4662 0
 UP BOUND x4662 1
 LO BOUND x4663 0
 UP BOUND x4663 1
 LO BOUND x4664 0
 UP BOUND x4664 1
 LO BOUND x4665 0
 UP BOUND x4665 1
 LO BOUND x4666 0
 UP BOUND x4666 1
 LO BOUND x4667 0
 UP BOUND x4667 1
 LO BOUND x4668 0
 UP BOUND x4668 1
 LO BOUND x4669 0
 UP BOUND x4669 1
 LO BOUND x4670 0
 UP BOUND x4670 1
 LO BOUND x4671 0
 UP BOUND x4671 1
 LO BOUND x4672 0
 UP BOUND x4672 1
 LO BOUND x4673 0
 UP BOUND x4673 1
 LO BOUND x4674 0
 UP BOUND x4674 1
 LO BOUND x4675 0
 UP BOUND x4675 1
 LO BOUND x4676 0
 UP BOUND x4676 1
 LO BOUND x4677 0
 UP BOUND x4677 1
 LO BOUND x4678 0
 UP BOUND x4678 1
 LO BOUND x4679 0
 UP BOUND x4679 1
 LO BOUND x4680 0
 UP BOUND x4680 1
 LO BOUND x4681 0
 UP BOUND x4681 1
 LO BOUND x4682 0
 UP BOUND x4682 1
 LO BOUND x4683 0
 UP BOUND x4683 1
 LO BOUND x4684 0
 UP BOUND x4684 1
 LO BOUND x4685 0
 UP BOUND x4685 1
 LO BOUND x4686 0
 UP BOUND x4686 1
ENDATA
