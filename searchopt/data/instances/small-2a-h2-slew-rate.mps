* Source:     Pyomo MPS Writer
* Format:     Free MPS
*
NAME searchopt_joint
OBJSENSE
 MAX
ROWS
 N  x2434
 E  c_e_x2435_
 E  c_e_x2436_
 E  c_e_x2437_
 E  c_e_x2438_
 E  c_e_x2439_
 E  c_e_x2440_
 E  c_e_x2441_
 E  c_e_x2442_
 E  c_e_x2443_
 E  c_e_x2444_
 E  c_e_x2445_
 E  c_e_x2446_
 E  c_e_x2447_
 L  c_u_x2448_
 E  c_e_x2449_
 L  c_u_x2450_
 E  c_e_x2451_
 L  c_u_x2452_
 E  c_e_x2453_
 L  c_u_x2454_
 E  c_e_x2455_
 L  c_u_x2456_
 E  c_e_x2457_
 L  c_u_x2458_
 E  c_e_x2459_
 L  c_u_x2460_
 E  c_e_x2461_
 L  c_u_x2462_
 E  c_e_x2463_
 L  c_u_x2464_
 E  c_e_x2465_
 L  c_u_x2466_
 E  c_e_x2467_
 L  c_u_x2468_
 E  c_e_x2469_
 L  c_u_x2470_
 E  c_e_x2471_
 L  c_u_x2472_
 E  c_e_x2473_
 L  c_u_x2474_
 E  c_e_x2475_
 L  c_u_x2476_
 E  c_e_x2477_
 L  c_u_x2478_
 E  c_e_x2479_
 L  c_u_x2480_
 E  c_e_x2481_
 L  c_u_x2482_
 E  c_e_x2483_
 L  c_u_x2484_
 E  c_e_x2485_
 L  c_u_x2486_
 E  c_e_x2487_
 L  c_u_x2488_
 E  c_e_x2489_
 L  c_u_x2490_
 E  c_e_x2491_
 L  c_u_x2492_
 E  c_e_x2493_
 L  c_u_x2494_
 E  c_e_x2495_
 L  c_u_x2496_
 E  c_e_x2497_
 L  c_u_x2498_
 E  c_e_x2499_
 L  c_u_x2500_
 E  c_e_x2501_
 L  c_u_x2502_
 E  c_e_x2503_
 E  c_e_x2504_
 E  c_e_x2505_
 E  c_e_x2506_
 E  c_e_x2507_
 E  c_e_x2508_
 E  c_e_x2509_
 L  c_u_x2510_
 E  c_e_x2511_
 L  c_u_x2512_
 E  c_e_x2513_
 L  c_u_x2514_
 E  c_e_x2515_
 L  c_u_x2516_
 E  c_e_x2517_
 L  c_u_x2518_
 E  c_e_x2519_
 L  c_u_x2520_
 E  c_e_x2521_
 L  c_u_x2522_
 E  c_e_x2523_
 L  c_u_x2524_
 E  c_e_x2525_
 L  c_u_x2526_
 E  c_e_x2527_
 L  c_u_x2528_
 E  c_e_x2529_
 L  c_u_x2530_
 E  c_e_x2531_
 L  c_u_x2532_
 E  c_e_x2533_
 L  c_u_x2534_
 E  c_e_x2535_
 L  c_u_x2536_
 E  c_e_x2537_
 L  c_u_x2538_
 E  c_e_x2539_
 L  c_u_x2540_
 E  c_e_x2541_
 L  c_u_x2542_
 E  c_e_x2543_
 L  c_u_x2544_
 E  c_e_x2545_
 L  c_u_x2546_
 E  c_e_x2547_
 L  c_u_x2548_
 E  c_e_x2549_
 L  c_u_x2550_
 E  c_e_x2551_
 L  c_u_x2552_
 E  c_e_x2553_
 L  c_u_x2554_
 E  c_e_x2555_
 L  c_u_x2556_
 E  c_e_x2557_
 L  c_u_x2558_
 E  c_e_x2559_
 L  c_u_x2560_
 E  c_e_x2561_
 L  c_u_x2562_
 L  c_u_x2563_
 L  c_u_x2564_
 L  c_u_x2565_
 L  c_u_x2566_
 L  c_u_x2567_
 L  c_u_x2568_
 L  c_u_x2569_
 L  c_u_x2570_
 L  c_u_x2571_
 L  c_u_x2572_
 L  c_u_x2573_
 L  c_u_x2574_
 L  c_u_x2575_
 L  c_u_x2576_
 L  c_u_x2577_
 L  c_u_x2578_
 L  c_u_x2579_
 L  c_u_x2580_
 L  c_u_x2581_
 L  c_u_x2582_
 L  c_u_x2583_
 L  c_u_x2584_
 L  c_u_x2585_
 L  c_u_x2586_
 L  c_u_x2587_
 L  c_u_x2588_
 L  c_u_x2589_
 L  c_u_x2590_
 L  c_u_x2591_
 L  c_u_x2592_
 L  c_u_x2593_
 L  c_u_x2594_
 L  c_u_x2595_
 L  c_u_x2596_
 L  c_u_x2597_
 L  c_u_x2598_
 L  c_u_x2599_
 L  c_u_x2600_
 L  c_u_x2601_
 L  c_u_x2602_
 L  c_u_x2603_
 L  c_u_x2604_
 L  c_u_x2605_
 L  c_u_x2606_
 L  c_u_x2607_
 L  c_u_x2608_
 L  c_u_x2609_
 L  c_u_x2610_
 L  c_u_x2611_
 L  c_u_x2612_
 L  c_u_x2613_
 L  c_u_x2614_
 L  c_u_x2615_
 L  c_u_x2616_
 L  c_u_x2617_
 L  c_u_x2618_
 L  c_u_x2619_
 L  c_u_x2620_
 L  c_u_x2621_
 L  c_u_x2622_
 L  c_u_x2623_
 L  c_u_x2624_
 L  c_u_x2625_
 L  c_u_x2626_
 L  c_u_x2627_
 L  c_u_x2628_
 L  c_u_x2629_
 L  c_u_x2630_
 L  c_u_x2631_
 L  c_u_x2632_
 L  c_u_x2633_
 L  c_u_x2634_
 L  c_u_x2635_
 L  c_u_x2636_
 L  c_u_x2637_
 L  c_u_x2638_
 L  c_u_x2639_
 L  c_u_x2640_
 L  c_u_x2641_
 L  c_u_x2642_
 L  c_u_x2643_
 L  c_u_x2644_
 L  c_u_x2645_
 L  c_u_x2646_
 L  c_u_x2647_
 L  c_u_x2648_
 L  c_u_x2649_
 L  c_u_x2650_
 L  c_u_x2651_
 L  c_u_x2652_
 L  c_u_x2653_
 L  c_u_x2654_
 L  c_u_x2655_
 L  c_u_x2656_
 L  c_u_x2657_
 L  c_u_x2658_
 L  c_u_x2659_
 L  c_u_x2660_
 L  c_u_x2661_
 L  c_u_x2662_
 L  c_u_x2663_
 L  c_u_x2664_
 L  c_u_x2665_
 L  c_u_x2666_
 L  c_u_x2667_
 L  c_u_x2668_
 L  c_u_x2669_
 L  c_u_x2670_
 L  c_u_x2671_
 L  c_u_x2672_
 L  c_u_x2673_
 L  c_u_x2674_
 L  c_u_x2675_
 L  c_u_x2676_
 L  c_u_x2677_
 L  c_u_x2678_
 L  c_u_x2679_
 L  c_u_x2680_
 L  c_u_x2681_
 L  c_u_x2682_
 L  c_u_x2683_
 L  c_u_x2684_
 L  c_u_x2685_
 L  c_u_x2686_
 L  c_u_x2687_
 L  c_u_x2688_
 L  c_u_x2689_
 L  c_u_x2690_
 L  c_u_x2691_
 L  c_u_x2692_
 L  c_u_x2693_
 L  c_u_x2694_
 L  c_u_x2695_
 L  c_u_x2696_
 L  c_u_x2697_
 L  c_u_x2698_
 L  c_u_x2699_
 L  c_u_x2700_
 L  c_u_x2701_
 L  c_u_x2702_
 L  c_u_x2703_
 L  c_u_x2704_
 L  c_u_x2705_
 L  c_u_x2706_
 L  c_u_x2707_
 L  c_u_x2708_
 L  c_u_x2709_
 L  c_u_x2710_
 L  c_u_x2711_
 L  c_u_x2712_
 L  c_u_x2713_
 L  c_u_x2714_
 L  c_u_x2715_
 L  c_u_x2716_
 L  c_u_x2717_
 L  c_u_x2718_
 L  c_u_x2719_
 L  c_u_x2720_
 L  c_u_x2721_
 L  c_u_x2722_
 L  c_u_x2723_
 L  c_u_x2724_
 L  c_u_x2725_
 L  c_u_x2726_
 L  c_u_x2727_
 L  c_u_x2728_
 L  c_u_x2729_
 L  c_u_x2730_
 L  c_u_x2731_
 L  c_u_x2732_
 L  c_u_x2733_
 L  c_u_x2734_
 L  c_u_x2735_
 L  c_u_x2736_
 L  c_u_x2737_
 L  c_u_x2738_
 L  c_u_x2739_
 L  c_u_x2740_
 L  c_u_x2741_
 L  c_u_x2742_
 L  c_u_x2743_
 L  c_u_x2744_
 L  c_u_x2745_
 L  c_u_x2746_
 L  c_u_x2747_
 L  c_u_x2748_
 L  c_u_x2749_
 L  c_u_x2750_
 L  c_u_x2751_
 L  c_u_x2752_
 L  c_u_x2753_
 L  c_u_x2754_
 L  c_u_x2755_
 L  c_u_x2756_
 L  c_u_x2757_
 L  c_u_x2758_
 L  c_u_x2759_
 L  c_u_x2760_
 L  c_u_x2761_
 L  c_u_x2762_
 L  c_u_x2763_
 L  c_u_x2764_
 L  c_u_x2765_
 L  c_u_x2766_
 L  c_u_x2767_
 L  c_u_x2768_
 L  c_u_x2769_
 L  c_u_x2770_
 L  c_u_x2771_
 L  c_u_x2772_
 L  c_u_x2773_
 L  c_u_x2774_
 L  c_u_x2775_
 L  c_u_x2776_
 L  c_u_x2777_
 L  c_u_x2778_
 L  c_u_x2779_
 L  c_u_x2780_
 L  c_u_x2781_
 L  c_u_x2782_
 L  c_u_x2783_
 L  c_u_x2784_
 L  c_u_x2785_
 L  c_u_x2786_
 L  c_u_x2787_
 L  c_u_x2788_
 L  c_u_x2789_
 L  c_u_x2790_
 L  c_u_x2791_
 L  c_u_x2792_
 L  c_u_x2793_
 L  c_u_x2794_
 L  c_u_x2795_
 L  c_u_x2796_
 L  c_u_x2797_
 L  c_u_x2798_
 L  c_u_x2799_
 L  c_u_x2800_
 L  c_u_x2801_
 L  c_u_x2802_
 L  c_u_x2803_
 L  c_u_x2804_
 L  c_u_x2805_
 L  c_u_x2806_
 L  c_u_x2807_
 L  c_u_x2808_
 L  c_u_x2809_
 L  c_u_x2810_
 L  c_u_x2811_
 L  c_u_x2812_
 L  c_u_x2813_
 L  c_u_x2814_
 L  c_u_x2815_
 L  c_u_x2816_
 L  c_u_x2817_
 L  c_u_x2818_
 L  c_u_x2819_
 L  c_u_x2820_
 L  c_u_x2821_
 L  c_u_x2822_
 L  c_u_x2823_
 L  c_u_x2824_
 L  c_u_x2825_
 L  c_u_x2826_
 L  c_u_x2827_
 L  c_u_x2828_
 L  c_u_x2829_
 L  c_u_x2830_
 L  c_u_x2831_
 L  c_u_x2832_
 L  c_u_x2833_
 L  c_u_x2834_
 L  c_u_x2835_
 L  c_u_x2836_
 L  c_u_x2837_
 L  c_u_x2838_
 L  c_u_x2839_
 L  c_u_x2840_
 L  c_u_x2841_
 L  c_u_x2842_
 L  c_u_x2843_
 L  c_u_x2844_
 L  c_u_x2845_
 L  c_u_x2846_
 L  c_u_x2847_
 L  c_u_x2848_
 L  c_u_x2849_
 L  c_u_x2850_
 L  c_u_x2851_
 L  c_u_x2852_
 L  c_u_x2853_
 L  c_u_x2854_
 L  c_u_x2855_
 L  c_u_x2856_
 L  c_u_x2857_
 L  c_u_x2858_
 L  c_u_x2859_
 L  c_u_x2860_
 L  c_u_x2861_
 L  c_u_x2862_
 L  c_u_x2863_
 L  c_u_x2864_
 L  c_u_x2865_
 L  c_u_x2866_
 L  c_u_x2867_
 L  c_u_x2868_
 L  c_u_x2869_
 L  c_u_x2870_
 L  c_u_x2871_
 L  c_u_x2872_
 L  c_u_x2873_
 L  c_u_x2874_
 L  c_u_x2875_
 L  c_u_x2876_
 L  c_u_x2877_
 L  c_u_x2878_
 L  c_u_x2879_
 L  c_u_x2880_
 L  c_u_x2881_
 L  c_u_x2882_
 L  c_u_x2883_
 L  c_u_x2884_
 L  c_u_x2885_
 L  c_u_x2886_
 L  c_u_x2887_
 L  c_u_x2888_
 L  c_u_x2889_
 L  c_u_x2890_
 L  c_u_x2891_
 L  c_u_x2892_
 L  c_u_x2893_
 L  c_u_x2894_
 L  c_u_x2895_
 L  c_u_x2896_
 L  c_u_x2897_
 L  c_u_x2898_
 L  c_u_x2899_
 L  c_u_x2900_
 L  c_u_x2901_
 L  c_u_x2902_
 L  c_u_x2903_
 L  c_u_x2904_
 L  c_u_x2905_
 L  c_u_x2906_
 L  c_u_x2907_
 L  c_u_x2908_
 L  c_u_x2909_
 L  c_u_x2910_
 L  c_u_x2911_
 L  c_u_x2912_
 L  c_u_x2913_
 L  c_u_x2914_
 L  c_u_x2915_
 L  c_u_x2916_
 L  c_u_x2917_
 L  c_u_x2918_
 L  c_u_x2919_
 L  c_u_x2920_
 L  c_u_x2921_
 L  c_u_x2922_
 L  c_u_x2923_
 L  c_u_x2924_
 L  c_u_x2925_
 L  c_u_x2926_
 L  c_u_x2927_
 L  c_u_x2928_
 L  c_u_x2929_
 L  c_u_x2930_
 L  c_u_x2931_
 L  c_u_x2932_
 L  c_u_x2933_
 L  c_u_x2934_
 L  c_u_x2935_
 L  c_u_x2936_
 L  c_u_x2937_
 L  c_u_x2938_
 L  c_u_x2939_
 L  c_u_x2940_
 L  c_u_x2941_
 L  c_u_x2942_
 L  c_u_x2943_
 L  c_u_x2944_
 L  c_u_x2945_
 L  c_u_x2946_
 L  c_u_x2947_
 L  c_u_x2948_
 L  c_u_x2949_
 L  c_u_x2950_
 L  c_u_x2951_
 L  c_u_x2952_
 L  c_u_x2953_
 L  c_u_x2954_
 L  c_u_x2955_
 L  c_u_x2956_
 L  c_u_x2957_
 L  c_u_x2958_
 L  c_u_x2959_
 L  c_u_x2960_
 L  c_u_x2961_
 L  c_u_x2962_
 L  c_u_x2963_
 L  c_u_x2964_
 L  c_u_x2965_
 L  c_u_x2966_
 L  c_u_x2967_
 L  c_u_x2968_
 L  c_u_x2969_
 L  c_u_x2970_
 L  c_u_x2971_
 L  c_u_x2972_
 L  c_u_x2973_
 L  c_u_x2974_
 L  c_u_x2975_
 L  c_u_x2976_
 L  c_u_x2977_
 L  c_u_x2978_
 L  c_u_x2979_
 L  c_u_x2980_
 L  c_u_x2981_
 L  c_u_x2982_
 L  c_u_x2983_
 L  c_u_x2984_
 L  c_u_x2985_
 L  c_u_x2986_
 L  c_u_x2987_
 L  c_u_x2988_
 L  c_u_x2989_
 L  c_u_x2990_
 L  c_u_x2991_
 L  c_u_x2992_
 L  c_u_x2993_
 L  c_u_x2994_
 L  c_u_x2995_
 L  c_u_x2996_
 L  c_u_x2997_
 L  c_u_x2998_
 L  c_u_x2999_
 L  c_u_x3000_
 L  c_u_x3001_
 L  c_u_x3002_
 L  c_u_x3003_
 L  c_u_x3004_
 L  c_u_x3005_
 L  c_u_x3006_
 L  c_u_x3007_
 L  c_u_x3008_
 L  c_u_x3009_
 L  c_u_x3010_
 L  c_u_x3011_
 L  c_u_x3012_
 L  c_u_x3013_
 L  c_u_x3014_
 L  c_u_x3015_
 L  c_u_x3016_
 L  c_u_x3017_
 L  c_u_x3018_
 L  c_u_x3019_
 L  c_u_x3020_
 L  c_u_x3021_
 L  c_u_x3022_
 L  c_u_x3023_
 L  c_u_x3024_
 L  c_u_x3025_
 L  c_u_x3026_
 L  c_u_x3027_
 L  c_u_x3028_
 L  c_u_x3029_
 L  c_u_x3030_
 L  c_u_x3031_
 L  c_u_x3032_
 L  c_u_x3033_
 L  c_u_x3034_
 L  c_u_x3035_
 L  c_u_x3036_
 L  c_u_x3037_
 L  c_u_x3038_
 L  c_u_x3039_
 L  c_u_x3040_
 L  c_u_x3041_
 L  c_u_x3042_
 L  c_u_x3043_
 L  c_u_x3044_
 L  c_u_x3045_
 L  c_u_x3046_
 L  c_u_x3047_
 L  c_u_x3048_
 L  c_u_x3049_
 L  c_u_x3050_
 L  c_u_x3051_
 L  c_u_x3052_
 L  c_u_x3053_
 L  c_u_x3054_
 L  c_u_x3055_
 L  c_u_x3056_
 L  c_u_x3057_
 L  c_u_x3058_
 L  c_u_x3059_
 L  c_u_x3060_
 L  c_u_x3061_
 L  c_u_x3062_
 L  c_u_x3063_
 L  c_u_x3064_
 L  c_u_x3065_
 L  c_u_x3066_
 L  c_u_x3067_
 L  c_u_x3068_
 L  c_u_x3069_
 L  c_u_x3070_
 L  c_u_x3071_
 L  c_u_x3072_
 L  c_u_x3073_
 L  c_u_x3074_
 L  c_u_x3075_
 L  c_u_x3076_
 L  c_u_x3077_
 L  c_u_x3078_
 L  c_u_x3079_
 L  c_u_x3080_
 L  c_u_x3081_
 L  c_u_x3082_
 L  c_u_x3083_
 L  c_u_x3084_
 L  c_u_x3085_
 L  c_u_x3086_
 L  c_u_x3087_
 L  c_u_x3088_
 L  c_u_x3089_
 L  c_u_x3090_
 L  c_u_x3091_
 L  c_u_x3092_
 L  c_u_x3093_
 L  c_u_x3094_
 L  c_u_x3095_
 L  c_u_x3096_
 L  c_u_x3097_
 L  c_u_x3098_
 L  c_u_x3099_
 L  c_u_x3100_
 L  c_u_x3101_
 L  c_u_x3102_
 L  c_u_x3103_
 L  c_u_x3104_
 L  c_u_x3105_
 L  c_u_x3106_
 L  c_u_x3107_
 L  c_u_x3108_
 L  c_u_x3109_
 L  c_u_x3110_
 L  c_u_x3111_
 L  c_u_x3112_
 L  c_u_x3113_
 L  c_u_x3114_
 L  c_u_x3115_
 L  c_u_x3116_
 L  c_u_x3117_
 L  c_u_x3118_
 L  c_u_x3119_
 L  c_u_x3120_
 L  c_u_x3121_
 L  c_u_x3122_
 L  c_u_x3123_
 L  c_u_x3124_
 L  c_u_x3125_
 L  c_u_x3126_
 L  c_u_x3127_
 L  c_u_x3128_
 L  c_u_x3129_
 L  c_u_x3130_
 L  c_u_x3131_
 L  c_u_x3132_
 L  c_u_x3133_
 L  c_u_x3134_
 L  c_u_x3135_
 L  c_u_x3136_
 L  c_u_x3137_
 L  c_u_x3138_
 L  c_u_x3139_
 L  c_u_x3140_
 L  c_u_x3141_
 L  c_u_x3142_
 L  c_u_x3143_
 L  c_u_x3144_
 L  c_u_x3145_
 L  c_u_x3146_
 L  c_u_x3147_
 L  c_u_x3148_
 L  c_u_x3149_
 L  c_u_x3150_
 L  c_u_x3151_
 L  c_u_x3152_
 L  c_u_x3153_
 L  c_u_x3154_
 L  c_u_x3155_
 L  c_u_x3156_
 L  c_u_x3157_
 L  c_u_x3158_
 L  c_u_x3159_
 L  c_u_x3160_
 L  c_u_x3161_
 L  c_u_x3162_
 L  c_u_x3163_
 L  c_u_x3164_
 L  c_u_x3165_
 L  c_u_x3166_
 L  c_u_x3167_
 L  c_u_x3168_
 L  c_u_x3169_
 L  c_u_x3170_
 L  c_u_x3171_
 L  c_u_x3172_
 L  c_u_x3173_
 L  c_u_x3174_
 L  c_u_x3175_
 L  c_u_x3176_
 L  c_u_x3177_
 L  c_u_x3178_
 L  c_u_x3179_
 L  c_u_x3180_
 L  c_u_x3181_
 L  c_u_x3182_
 L  c_u_x3183_
 L  c_u_x3184_
 L  c_u_x3185_
 L  c_u_x3186_
 L  c_u_x3187_
 L  c_u_x3188_
 L  c_u_x3189_
 L  c_u_x3190_
 L  c_u_x3191_
 L  c_u_x3192_
 L  c_u_x3193_
 L  c_u_x3194_
 L  c_u_x3195_
 L  c_u_x3196_
 L  c_u_x3197_
 L  c_u_x3198_
 L  c_u_x3199_
 L  c_u_x3200_
 L  c_u_x3201_
 L  c_u_x3202_
 L  c_u_x3203_
 L  c_u_x3204_
 L  c_u_x3205_
 L  c_u_x3206_
 L  c_u_x3207_
 L  c_u_x3208_
 L  c_u_x3209_
 L  c_u_x3210_
 L  c_u_x3211_
 L  c_u_x3212_
 L  c_u_x3213_
 L  c_u_x3214_
 L  c_u_x3215_
 L  c_u_x3216_
 L  c_u_x3217_
 L  c_u_x3218_
 L  c_u_x3219_
 L  c_u_x3220_
 L  c_u_x3221_
 L  c_u_x3222_
 L  c_u_x3223_
 L  c_u_x3224_
 L  c_u_x3225_
 L  c_u_x3226_
 L  c_u_x3227_
 L  c_u_x3228_
 L  c_u_x3229_
 L  c_u_x3230_
 L  c_u_x3231_
 L  c_u_x3232_
 L  c_u_x3233_
 L  c_u_x3234_
 L  c_u_x3235_
 L  c_u_x3236_
 L  c_u_x3237_
 L  c_u_x3238_
 L  c_u_x3239_
 L  c_u_x3240_
 L  c_u_x3241_
 L  c_u_x3242_
 L  c_u_x3243_
 L  c_u_x3244_
 L  c_u_x3245_
 L  c_u_x3246_
 L  c_u_x3247_
 L  c_u_x3248_
 L  c_u_x3249_
 L  c_u_x3250_
 L  c_u_x3251_
 L  c_u_x3252_
 L  c_u_x3253_
 L  c_u_x3254_
 L  c_u_x3255_
 L  c_u_x3256_
 L  c_u_x3257_
 L  c_u_x3258_
 L  c_u_x3259_
 L  c_u_x3260_
 L  c_u_x3261_
 L  c_u_x3262_
 L  c_u_x3263_
 L  c_u_x3264_
 L  c_u_x3265_
 L  c_u_x3266_
 L  c_u_x3267_
 L  c_u_x3268_
 L  c_u_x3269_
 L  c_u_x3270_
 L  c_u_x3271_
 L  c_u_x3272_
 L  c_u_x3273_
 L  c_u_x3274_
 L  c_u_x3275_
 L  c_u_x3276_
 L  c_u_x3277_
 L  c_u_x3278_
 L  c_u_x3279_
 L  c_u_x3280_
 L  c_u_x3281_
 L  c_u_x3282_
 L  c_u_x3283_
 L  c_u_x3284_
 L  c_u_x3285_
 L  c_u_x3286_
 L  c_u_x3287_
 L  c_u_x3288_
 L  c_u_x3289_
 L  c_u_x3290_
 L  c_u_x3291_
 L  c_u_x3292_
 L  c_u_x3293_
 L  c_u_x3294_
 L  c_u_x3295_
 L  c_u_x3296_
 L  c_u_x3297_
 L  c_u_x3298_
 L  c_u_x3299_
 L  c_u_x3300_
 L  c_u_x3301_
 L  c_u_x3302_
 L  c_u_x3303_
 L  c_u_x3304_
 L  c_u_x3305_
 L  c_u_x3306_
 L  c_u_x3307_
 L  c_u_x3308_
 L  c_u_x3309_
 L  c_u_x3310_
 L  c_u_x3311_
 L  c_u_x3312_
 L  c_u_x3313_
 L  c_u_x3314_
 L  c_u_x3315_
 L  c_u_x3316_
 L  c_u_x3317_
 L  c_u_x3318_
 L  c_u_x3319_
 L  c_u_x3320_
 L  c_u_x3321_
 L  c_u_x3322_
 L  c_u_x3323_
 L  c_u_x3324_
 L  c_u_x3325_
 L  c_u_x3326_
 L  c_u_x3327_
 L  c_u_x3328_
 L  c_u_x3329_
 L  c_u_x3330_
 L  c_u_x3331_
 L  c_u_x3332_
 L  c_u_x3333_
 L  c_u_x3334_
 L  c_u_x3335_
 L  c_u_x3336_
 L  c_u_x3337_
 L  c_u_x3338_
 L  c_u_x3339_
 L  c_u_x3340_
 L  c_u_x3341_
 L  c_u_x3342_
 L  c_u_x3343_
 L  c_u_x3344_
 L  c_u_x3345_
 L  c_u_x3346_
 L  c_u_x3347_
 L  c_u_x3348_
 L  c_u_x3349_
 L  c_u_x3350_
 L  c_u_x3351_
 L  c_u_x3352_
 L  c_u_x3353_
 L  c_u_x3354_
 L  c_u_x3355_
 L  c_u_x3356_
 L  c_u_x3357_
 L  c_u_x3358_
 L  c_u_x3359_
 L  c_u_x3360_
 L  c_u_x3361_
 L  c_u_x3362_
 L  c_u_x3363_
 L  c_u_x3364_
 L  c_u_x3365_
 L  c_u_x3366_
 L  c_u_x3367_
 L  c_u_x3368_
 L  c_u_x3369_
 L  c_u_x3370_
 L  c_u_x3371_
 L  c_u_x3372_
 L  c_u_x3373_
 L  c_u_x3374_
 L  c_u_x3375_
 L  c_u_x3376_
 L  c_u_x3377_
 L  c_u_x3378_
 L  c_u_x3379_
 L  c_u_x3380_
 L  c_u_x3381_
 L  c_u_x3382_
 L  c_u_x3383_
 L  c_u_x3384_
 L  c_u_x3385_
 L  c_u_x3386_
 L  c_u_x3387_
 L  c_u_x3388_
 L  c_u_x3389_
 L  c_u_x3390_
 L  c_u_x3391_
 L  c_u_x3392_
 L  c_u_x3393_
 L  c_u_x3394_
 L  c_u_x3395_
 L  c_u_x3396_
 L  c_u_x3397_
 L  c_u_x3398_
 L  c_u_x3399_
 L  c_u_x3400_
 L  c_u_x3401_
 L  c_u_x3402_
 L  c_u_x3403_
 L  c_u_x3404_
 L  c_u_x3405_
 L  c_u_x3406_
 L  c_u_x3407_
 L  c_u_x3408_
 L  c_u_x3409_
 L  c_u_x3410_
 L  c_u_x3411_
 L  c_u_x3412_
 L  c_u_x3413_
 L  c_u_x3414_
 L  c_u_x3415_
 L  c_u_x3416_
 L  c_u_x3417_
 L  c_u_x3418_
 L  c_u_x3419_
 L  c_u_x3420_
 L  c_u_x3421_
 L  c_u_x3422_
 L  c_u_x3423_
 L  c_u_x3424_
 L  c_u_x3425_
 L  c_u_x3426_
 L  c_u_x3427_
 L  c_u_x3428_
 L  c_u_x3429_
 L  c_u_x3430_
 L  c_u_x3431_
 L  c_u_x3432_
 L  c_u_x3433_
 L  c_u_x3434_
 L  c_u_x3435_
 L  c_u_x3436_
 L  c_u_x3437_
 L  c_u_x3438_
 L  c_u_x3439_
 L  c_u_x3440_
 L  c_u_x3441_
 L  c_u_x3442_
 L  c_u_x3443_
 L  c_u_x3444_
 L  c_u_x3445_
 L  c_u_x3446_
 L  c_u_x3447_
 L  c_u_x3448_
 L  c_u_x3449_
 L  c_u_x3450_
 L  c_u_x3451_
 L  c_u_x3452_
 L  c_u_x3453_
 L  c_u_x3454_
 L  c_u_x3455_
 L  c_u_x3456_
 L  c_u_x3457_
 L  c_u_x3458_
 L  c_u_x3459_
 L  c_u_x3460_
 L  c_u_x3461_
 L  c_u_x3462_
 L  c_u_x3463_
 L  c_u_x3464_
 L  c_u_x3465_
 L  c_u_x3466_
 L  c_u_x3467_
 L  c_u_x3468_
 L  c_u_x3469_
 L  c_u_x3470_
 L  c_u_x3471_
 L  c_u_x3472_
 L  c_u_x3473_
 L  c_u_x3474_
 L  c_u_x3475_
 L  c_u_x3476_
 L  c_u_x3477_
 L  c_u_x3478_
 L  c_u_x3479_
 L  c_u_x3480_
 L  c_u_x3481_
 L  c_u_x3482_
 L  c_u_x3483_
 L  c_u_x3484_
 L  c_u_x3485_
 L  c_u_x3486_
 L  c_u_x3487_
 L  c_u_x3488_
 L  c_u_x3489_
 L  c_u_x3490_
 L  c_u_x3491_
 L  c_u_x3492_
 L  c_u_x3493_
 L  c_u_x3494_
 L  c_u_x3495_
 L  c_u_x3496_
 L  c_u_x3497_
 L  c_u_x3498_
 L  c_u_x3499_
 L  c_u_x3500_
 L  c_u_x3501_
 L  c_u_x3502_
 L  c_u_x3503_
 L  c_u_x3504_
 L  c_u_x3505_
 L  c_u_x3506_
 L  c_u_x3507_
 L  c_u_x3508_
 L  c_u_x3509_
 L  c_u_x3510_
 L  c_u_x3511_
 L  c_u_x3512_
 L  c_u_x3513_
 L  c_u_x3514_
 L  c_u_x3515_
 L  c_u_x3516_
 L  c_u_x3517_
 L  c_u_x3518_
 L  c_u_x3519_
 L  c_u_x3520_
 L  c_u_x3521_
 L  c_u_x3522_
 L  c_u_x3523_
 L  c_u_x3524_
 L  c_u_x3525_
 L  c_u_x3526_
 L  c_u_x3527_
 L  c_u_x3528_
 L  c_u_x3529_
 L  c_u_x3530_
 L  c_u_x3531_
 L  c_u_x3532_
 L  c_u_x3533_
 L  c_u_x3534_
 L  c_u_x3535_
 L  c_u_x3536_
 L  c_u_x3537_
 L  c_u_x3538_
 L  c_u_x3539_
 L  c_u_x3540_
 L  c_u_x3541_
 L  c_u_x3542_
 L  c_u_x3543_
 L  c_u_x3544_
 L  c_u_x3545_
 L  c_u_x3546_
 L  c_u_x3547_
 L  c_u_x3548_
 L  c_u_x3549_
 L  c_u_x3550_
 L  c_u_x3551_
 L  c_u_x3552_
 L  c_u_x3553_
 L  c_u_x3554_
 L  c_u_x3555_
 L  c_u_x3556_
 L  c_u_x3557_
 L  c_u_x3558_
 L  c_u_x3559_
 L  c_u_x3560_
 L  c_u_x3561_
 L  c_u_x3562_
 L  c_u_x3563_
 L  c_u_x3564_
 L  c_u_x3565_
 L  c_u_x3566_
 L  c_u_x3567_
 L  c_u_x3568_
 L  c_u_x3569_
 L  c_u_x3570_
 L  c_u_x3571_
 L  c_u_x3572_
 L  c_u_x3573_
 L  c_u_x3574_
 L  c_u_x3575_
 L  c_u_x3576_
 L  c_u_x3577_
 L  c_u_x3578_
 L  c_u_x3579_
 L  c_u_x3580_
 L  c_u_x3581_
 L  c_u_x3582_
 L  c_u_x3583_
 L  c_u_x3584_
 L  c_u_x3585_
 L  c_u_x3586_
 L  c_u_x3587_
 L  c_u_x3588_
 L  c_u_x3589_
 L  c_u_x3590_
 L  c_u_x3591_
 L  c_u_x3592_
 L  c_u_x3593_
 L  c_u_x3594_
 L  c_u_x3595_
 L  c_u_x3596_
 L  c_u_x3597_
 L  c_u_x3598_
 L  c_u_x3599_
 L  c_u_x3600_
 L  c_u_x3601_
 L  c_u_x3602_
 L  c_u_x3603_
 L  c_u_x3604_
 L  c_u_x3605_
 L  c_u_x3606_
 L  c_u_x3607_
 L  c_u_x3608_
 L  c_u_x3609_
 L  c_u_x3610_
 L  c_u_x3611_
 L  c_u_x3612_
 L  c_u_x3613_
 L  c_u_x3614_
 L  c_u_x3615_
 L  c_u_x3616_
 L  c_u_x3617_
 L  c_u_x3618_
 L  c_u_x3619_
 L  c_u_x3620_
 L  c_u_x3621_
 L  c_u_x3622_
 L  c_u_x3623_
 L  c_u_x3624_
 L  c_u_x3625_
 L  c_u_x3626_
 L  c_u_x3627_
 L  c_u_x3628_
 L  c_u_x3629_
 L  c_u_x3630_
 L  c_u_x3631_
 L  c_u_x3632_
 L  c_u_x3633_
 L  c_u_x3634_
 L  c_u_x3635_
 L  c_u_x3636_
 L  c_u_x3637_
 L  c_u_x3638_
 L  c_u_x3639_
 L  c_u_x3640_
 L  c_u_x3641_
 L  c_u_x3642_
 L  c_u_x3643_
 L  c_u_x3644_
 L  c_u_x3645_
 L  c_u_x3646_
 L  c_u_x3647_
 L  c_u_x3648_
 L  c_u_x3649_
 L  c_u_x3650_
 L  c_u_x3651_
 L  c_u_x3652_
 L  c_u_x3653_
 L  c_u_x3654_
 L  c_u_x3655_
 L  c_u_x3656_
 L  c_u_x3657_
 L  c_u_x3658_
 L  c_u_x3659_
 L  c_u_x3660_
 L  c_u_x3661_
 L  c_u_x3662_
 L  c_u_x3663_
 L  c_u_x3664_
 L  c_u_x3665_
 L  c_u_x3666_
 L  c_u_x3667_
 L  c_u_x3668_
 L  c_u_x3669_
 L  c_u_x3670_
 L  c_u_x3671_
 L  c_u_x3672_
 L  c_u_x3673_
 L  c_u_x3674_
 L  c_u_x3675_
 L  c_u_x3676_
 L  c_u_x3677_
 L  c_u_x3678_
 L  c_u_x3679_
 L  c_u_x3680_
 L  c_u_x3681_
 L  c_u_x3682_
 L  c_u_x3683_
 L  c_u_x3684_
 L  c_u_x3685_
 L  c_u_x3686_
 L  c_u_x3687_
 L  c_u_x3688_
 L  c_u_x3689_
 L  c_u_x3690_
 L  c_u_x3691_
 L  c_u_x3692_
 L  c_u_x3693_
 L  c_u_x3694_
 L  c_u_x3695_
 L  c_u_x3696_
 L  c_u_x3697_
 L  c_u_x3698_
 L  c_u_x3699_
 L  c_u_x3700_
 L  c_u_x3701_
 L  c_u_x3702_
 L  c_u_x3703_
 L  c_u_x3704_
 L  c_u_x3705_
 L  c_u_x3706_
 L  c_u_x3707_
 L  c_u_x3708_
 L  c_u_x3709_
 L  c_u_x3710_
 L  c_u_x3711_
 L  c_u_x3712_
 L  c_u_x3713_
 L  c_u_x3714_
 L  c_u_x3715_
 L  c_u_x3716_
 L  c_u_x3717_
 L  c_u_x3718_
 L  c_u_x3719_
 L  c_u_x3720_
 L  c_u_x3721_
 L  c_u_x3722_
 L  c_u_x3723_
 L  c_u_x3724_
 L  c_u_x3725_
 L  c_u_x3726_
 L  c_u_x3727_
 L  c_u_x3728_
 L  c_u_x3729_
 L  c_u_x3730_
 L  c_u_x3731_
 L  c_u_x3732_
 L  c_u_x3733_
 L  c_u_x3734_
 L  c_u_x3735_
 L  c_u_x3736_
 L  c_u_x3737_
 L  c_u_x3738_
 L  c_u_x3739_
 L  c_u_x3740_
 L  c_u_x3741_
 L  c_u_x3742_
 L  c_u_x3743_
 L  c_u_x3744_
 L  c_u_x3745_
 L  c_u_x3746_
 L  c_u_x3747_
 L  c_u_x3748_
 L  c_u_x3749_
 L  c_u_x3750_
 L  c_u_x3751_
 L  c_u_x3752_
 L  c_u_x3753_
 L  c_u_x3754_
 L  c_u_x3755_
 L  c_u_x3756_
 L  c_u_x3757_
 L  c_u_x3758_
 L  c_u_x3759_
 L  c_u_x3760_
 L  c_u_x3761_
 L  c_u_x3762_
 L  c_u_x3763_
 L  c_u_x3764_
 L  c_u_x3765_
 L  c_u_x3766_
 L  c_u_x3767_
 L  c_u_x3768_
 L  c_u_x3769_
 L  c_u_x3770_
 L  c_u_x3771_
 L  c_u_x3772_
 L  c_u_x3773_
 L  c_u_x3774_
 L  c_u_x3775_
 L  c_u_x3776_
 L  c_u_x3777_
 L  c_u_x3778_
 L  c_u_x3779_
 L  c_u_x3780_
 L  c_u_x3781_
 L  c_u_x3782_
 L  c_u_x3783_
 L  c_u_x3784_
 L  c_u_x3785_
 L  c_u_x3786_
 L  c_u_x3787_
 L  c_u_x3788_
 L  c_u_x3789_
 L  c_u_x3790_
 L  c_u_x3791_
 L  c_u_x3792_
 L  c_u_x3793_
 L  c_u_x3794_
 L  c_u_x3795_
 L  c_u_x3796_
 L  c_u_x3797_
 L  c_u_x3798_
 L  c_u_x3799_
 L  c_u_x3800_
 L  c_u_x3801_
 L  c_u_x3802_
 L  c_u_x3803_
 L  c_u_x3804_
 L  c_u_x3805_
 L  c_u_x3806_
 L  c_u_x3807_
 L  c_u_x3808_
 L  c_u_x3809_
 L  c_u_x3810_
 L  c_u_x3811_
 L  c_u_x3812_
 L  c_u_x3813_
 L  c_u_x3814_
 L  c_u_x3815_
 L  c_u_x3816_
 L  c_u_x3817_
 L  c_u_x3818_
 L  c_u_x3819_
 L  c_u_x3820_
 L  c_u_x3821_
 L  c_u_x3822_
 L  c_u_x3823_
 L  c_u_x3824_
 L  c_u_x3825_
 L  c_u_x3826_
 L  c_u_x3827_
 L  c_u_x3828_
 L  c_u_x3829_
 L  c_u_x3830_
 L  c_u_x3831_
 L  c_u_x3832_
 L  c_u_x3833_
 L  c_u_x3834_
 L  c_u_x3835_
 L  c_u_x3836_
 L  c_u_x3837_
 L  c_u_x3838_
 L  c_u_x3839_
 L  c_u_x3840_
 L  c_u_x3841_
 L  c_u_x3842_
 L  c_u_x3843_
 L  c_u_x3844_
 L  c_u_x3845_
 L  c_u_x3846_
 L  c_u_x3847_
 L  c_u_x3848_
 L  c_u_x3849_
 L  c_u_x3850_
 L  c_u_x3851_
 L  c_u_x3852_
 L  c_u_x3853_
 L  c_u_x3854_
 L  c_u_x3855_
 L  c_u_x3856_
 L  c_u_x3857_
 L  c_u_x3858_
 L  c_u_x3859_
 L  c_u_x3860_
 L  c_u_x3861_
 L  c_u_x3862_
 L  c_u_x3863_
 L  c_u_x3864_
 L  c_u_x3865_
 L  c_u_x3866_
 L  c_u_x3867_
 L  c_u_x3868_
 L  c_u_x3869_
 L  c_u_x3870_
 L  c_u_x3871_
 L  c_u_x3872_
 L  c_u_x3873_
 L  c_u_x3874_
 L  c_u_x3875_
 L  c_u_x3876_
 L  c_u_x3877_
 L  c_u_x3878_
 L  c_u_x3879_
 L  c_u_x3880_
 L  c_u_x3881_
 L  c_u_x3882_
 L  c_u_x3883_
 L  c_u_x3884_
 L  c_u_x3885_
 L  c_u_x3886_
 L  c_u_x3887_
 L  c_u_x3888_
 L  c_u_x3889_
 L  c_u_x3890_
 L  c_u_x3891_
 L  c_u_x3892_
 L  c_u_x3893_
 L  c_u_x3894_
 L  c_u_x3895_
 L  c_u_x3896_
 L  c_u_x3897_
 L  c_u_x3898_
 L  c_u_x3899_
 L  c_u_x3900_
 L  c_u_x3901_
 L  c_u_x3902_
 L  c_u_x3903_
 L  c_u_x3904_
 L  c_u_x3905_
 L  c_u_x3906_
 L  c_u_x3907_
 L  c_u_x3908_
 L  c_u_x3909_
 L  c_u_x3910_
 L  c_u_x3911_
 L  c_u_x3912_
 L  c_u_x3913_
 L  c_u_x3914_
 L  c_u_x3915_
 L  c_u_x3916_
 L  c_u_x3917_
 L  c_u_x3918_
 L  c_u_x3919_
 L  c_u_x3920_
 L  c_u_x3921_
 L  c_u_x3922_
 L  c_u_x3923_
 L  c_u_x3924_
 L  c_u_x3925_
 L  c_u_x3926_
 L  c_u_x3927_
 L  c_u_x3928_
 L  c_u_x3929_
 L  c_u_x3930_
 L  c_u_x3931_
 L  c_u_x3932_
 L  c_u_x3933_
 L  c_u_x3934_
 L  c_u_x3935_
 L  c_u_x3936_
 L  c_u_x3937_
 L  c_u_x3938_
 L  c_u_x3939_
 L  c_u_x3940_
 L  c_u_x3941_
 L  c_u_x3942_
 L  c_u_x3943_
 L  c_u_x3944_
 L  c_u_x3945_
 L  c_u_x3946_
 L  c_u_x3947_
 L  c_u_x3948_
 L  c_u_x3949_
 L  c_u_x3950_
 L  c_u_x3951_
 L  c_u_x3952_
 L  c_u_x3953_
 L  c_u_x3954_
 L  c_u_x3955_
 L  c_u_x3956_
 L  c_u_x3957_
 L  c_u_x3958_
 L  c_u_x3959_
 L  c_u_x3960_
 L  c_u_x3961_
 L  c_u_x3962_
 L  c_u_x3963_
 L  c_u_x3964_
 L  c_u_x3965_
 L  c_u_x3966_
 L  c_u_x3967_
 L  c_u_x3968_
 L  c_u_x3969_
 L  c_u_x3970_
 L  c_u_x3971_
 L  c_u_x3972_
 L  c_u_x3973_
 L  c_u_x3974_
 L  c_u_x3975_
 L  c_u_x3976_
 L  c_u_x3977_
 L  c_u_x3978_
 L  c_u_x3979_
 L  c_u_x3980_
 L  c_u_x3981_
 L  c_u_x3982_
 L  c_u_x3983_
 L  c_u_x3984_
 L  c_u_x3985_
 L  c_u_x3986_
 L  c_u_x3987_
 L  c_u_x3988_
 L  c_u_x3989_
 L  c_u_x3990_
 L  c_u_x3991_
 L  c_u_x3992_
 L  c_u_x3993_
 L  c_u_x3994_
 L  c_u_x3995_
 L  c_u_x3996_
 L  c_u_x3997_
 L  c_u_x3998_
 L  c_u_x3999_
 L  c_u_x4000_
 L  c_u_x4001_
 L  c_u_x4002_
 L  c_u_x4003_
 L  c_u_x4004_
 L  c_u_x4005_
 L  c_u_x4006_
 L  c_u_x4007_
 L  c_u_x4008_
 L  c_u_x4009_
 L  c_u_x4010_
 L  c_u_x4011_
 L  c_u_x4012_
 L  c_u_x4013_
 L  c_u_x4014_
 L  c_u_x4015_
 L  c_u_x4016_
 L  c_u_x4017_
 L  c_u_x4018_
 L  c_u_x4019_
 L  c_u_x4020_
 L  c_u_x4021_
 L  c_u_x4022_
 L  c_u_x4023_
 L  c_u_x4024_
 L  c_u_x4025_
 L  c_u_x4026_
 L  c_u_x4027_
 L  c_u_x4028_
 L  c_u_x4029_
 L  c_u_x4030_
 L  c_u_x4031_
 L  c_u_x4032_
 L  c_u_x4033_
 L  c_u_x4034_
 L  c_u_x4035_
 L  c_u_x4036_
 L  c_u_x4037_
 L  c_u_x4038_
 L  c_u_x4039_
 L  c_u_x4040_
 L  c_u_x4041_
 L  c_u_x4042_
 L  c_u_x4043_
 L  c_u_x4044_
 L  c_u_x4045_
 L  c_u_x4046_
 L  c_u_x4047_
 L  c_u_x4048_
 L  c_u_x4049_
 L  c_u_x4050_
 L  c_u_x4051_
 L  c_u_x4052_
 L  c_u_x4053_
 L  c_u_x4054_
 L  c_u_x4055_
 L  c_u_x4056_
 L  c_u_x4057_
 L  c_u_x4058_
COLUMNS
     x1 c_e_x2437_ -1
     x1 c_u_x2563_ -1
     x1 c_u_x2781_ 1
     x2 c_e_x2437_ -1
     x2 c_u_x2564_ -1
     x3 c_e_x2437_ -1
     x3 c_u_x2565_ -1
     x3 c_u_x2783_ 1
     x5 c_e_x2437_ -1
     x5 c_u_x2584_ -1
     x5 c_u_x2781_ 1
     x6 c_e_x2437_ -1
     x6 c_u_x2585_ -1
     x7 c_e_x2437_ -1
     x7 c_u_x2586_ -1
     x8 c_e_x2437_ -1
     x8 c_u_x2605_ -1
     x8 c_u_x2780_ 1
     x8 c_u_x2781_ 1
     x9 c_e_x2437_ -1
     x9 c_u_x2606_ -1
     x9 c_u_x2781_ 1
     x10 c_e_x2437_ -1
     x10 c_u_x2607_ -1
     x10 c_u_x2779_ 1
     x11 c_e_x2438_ -1
     x11 c_u_x2563_ -1
     x11 c_u_x2779_ 1
     x11 c_u_x2787_ 1
     x11 c_u_x2789_ 1
     x11 c_u_x2791_ 1
     x12 c_e_x2438_ -1
     x12 c_u_x2564_ -1
     x13 c_e_x2438_ -1
     x13 c_u_x2565_ -1
     x13 c_u_x2780_ 1
     x14 c_e_x2438_ -1
     x14 c_u_x2566_ -1
     x14 c_u_x2781_ 1
     x14 c_u_x2785_ 1
     x14 c_u_x2788_ 1
     x14 c_u_x2790_ 1
     x15 c_e_x2438_ -1
     x15 c_u_x2584_ -1
     x15 c_u_x2782_ 1
     x15 c_u_x2787_ 1
     x15 c_u_x2789_ 1
     x16 c_e_x2438_ -1
     x16 c_u_x2585_ -1
     x17 c_e_x2438_ -1
     x17 c_u_x2586_ -1
     x18 c_e_x2438_ -1
     x18 c_u_x2605_ -1
     x18 c_u_x2783_ 1
     x18 c_u_x2786_ 1
     x18 c_u_x2787_ 1
     x18 c_u_x2789_ 1
     x19 c_e_x2438_ -1
     x19 c_u_x2606_ -1
     x19 c_u_x2784_ 1
     x19 c_u_x2787_ 1
     x20 c_e_x2439_ -1
     x20 c_u_x2563_ -1
     x20 c_u_x2785_ 1
     x20 c_u_x2793_ 1
     x20 c_u_x2794_ 1
     x20 c_u_x2796_ 1
     x20 c_u_x2798_ 1
     x21 c_e_x2439_ -1
     x21 c_u_x2564_ -1
     x21 c_u_x2794_ 1
     x22 c_e_x2439_ -1
     x22 c_u_x2565_ -1
     x22 c_u_x2786_ 1
     x23 c_e_x2439_ -1
     x23 c_u_x2566_ -1
     x23 c_u_x2787_ 1
     x23 c_u_x2792_ 1
     x23 c_u_x2795_ 1
     x23 c_u_x2797_ 1
     x24 c_e_x2439_ -1
     x24 c_u_x2584_ -1
     x24 c_u_x2788_ 1
     x24 c_u_x2793_ 1
     x24 c_u_x2794_ 1
     x24 c_u_x2796_ 1
     x25 c_e_x2439_ -1
     x25 c_u_x2585_ -1
     x25 c_u_x2794_ 1
     x26 c_e_x2439_ -1
     x26 c_u_x2586_ -1
     x27 c_e_x2439_ -1
     x27 c_u_x2587_ -1
     x27 c_u_x2789_ 1
     x27 c_u_x2792_ 1
     x27 c_u_x2795_ 1
     x28 c_e_x2439_ -1
     x28 c_u_x2606_ -1
     x28 c_u_x2790_ 1
     x28 c_u_x2793_ 1
     x28 c_u_x2794_ 1
     x29 c_e_x2439_ -1
     x29 c_u_x2607_ -1
     x29 c_u_x2791_ 1
     x29 c_u_x2792_ 1
     x29 c_u_x2794_ 1
     x30 c_e_x2440_ -1
     x30 c_u_x2563_ -1
     x30 c_u_x2792_ 1
     x30 c_u_x2801_ 1
     x30 c_u_x2802_ 1
     x30 c_u_x2803_ 1
     x30 c_u_x2805_ 1
     x30 c_u_x2806_ 1
     x30 c_u_x2807_ 1
     x30 c_u_x2808_ 1
     x31 c_e_x2440_ -1
     x31 c_u_x2564_ -1
     x31 c_u_x2802_ 1
     x31 c_u_x2803_ 1
     x31 c_u_x2806_ 1
     x31 c_u_x2808_ 1
     x32 c_e_x2440_ -1
     x32 c_u_x2565_ -1
     x32 c_u_x2803_ 1
     x33 c_e_x2440_ -1
     x33 c_u_x2566_ -1
     x33 c_u_x2793_ 1
     x33 c_u_x2799_ 1
     x34 c_e_x2440_ -1
     x34 c_u_x2567_ -1
     x34 c_u_x2794_ 1
     x34 c_u_x2799_ 1
     x34 c_u_x2800_ 1
     x34 c_u_x2804_ 1
     x34 c_u_x2807_ 1
     x35 c_e_x2440_ -1
     x35 c_u_x2584_ -1
     x35 c_u_x2795_ 1
     x35 c_u_x2801_ 1
     x35 c_u_x2802_ 1
     x35 c_u_x2803_ 1
     x35 c_u_x2805_ 1
     x35 c_u_x2806_ 1
     x35 c_u_x2808_ 1
     x36 c_e_x2440_ -1
     x36 c_u_x2585_ -1
     x36 c_u_x2802_ 1
     x36 c_u_x2803_ 1
     x36 c_u_x2806_ 1
     x37 c_e_x2440_ -1
     x37 c_u_x2586_ -1
     x37 c_u_x2803_ 1
     x38 c_e_x2440_ -1
     x38 c_u_x2587_ -1
     x38 c_u_x2796_ 1
     x38 c_u_x2799_ 1
     x39 c_e_x2440_ -1
     x39 c_u_x2606_ -1
     x39 c_u_x2797_ 1
     x39 c_u_x2801_ 1
     x39 c_u_x2802_ 1
     x39 c_u_x2803_ 1
     x39 c_u_x2806_ 1
     x40 c_e_x2440_ -1
     x40 c_u_x2607_ -1
     x40 c_u_x2798_ 1
     x40 c_u_x2799_ 1
     x40 c_u_x2802_ 1
     x40 c_u_x2803_ 1
     x41 c_e_x2441_ -1
     x41 c_u_x2563_ -1
     x41 c_u_x2799_ 1
     x41 c_u_x2811_ 1
     x41 c_u_x2812_ 1
     x41 c_u_x2813_ 1
     x41 c_u_x2816_ 1
     x41 c_u_x2817_ 1
     x41 c_u_x2818_ 1
     x41 c_u_x2819_ 1
     x41 c_u_x2820_ 1
     x41 c_u_x2831_ 1
     x41 c_u_x2832_ 1
     x42 c_e_x2441_ -1
     x42 c_u_x2564_ -1
     x42 c_u_x2800_ 1
     x42 c_u_x2812_ 1
     x42 c_u_x2813_ 1
     x42 c_u_x2817_ 1
     x42 c_u_x2818_ 1
     x42 c_u_x2819_ 1
     x42 c_u_x2820_ 1
     x43 c_e_x2441_ -1
     x43 c_u_x2565_ -1
     x43 c_u_x2813_ 1
     x43 c_u_x2818_ 1
     x43 c_u_x2820_ 1
     x44 c_e_x2441_ -1
     x44 c_u_x2566_ -1
     x44 c_u_x2801_ 1
     x45 c_e_x2441_ -1
     x45 c_u_x2567_ -1
     x45 c_u_x2802_ 1
     x45 c_u_x2809_ 1
     x45 c_u_x2814_ 1
     x46 c_e_x2441_ -1
     x46 c_u_x2568_ -1
     x46 c_u_x2803_ 1
     x46 c_u_x2809_ 1
     x46 c_u_x2810_ 1
     x46 c_u_x2814_ 1
     x46 c_u_x2815_ 1
     x46 c_u_x2819_ 1
     x47 c_e_x2441_ -1
     x47 c_u_x2585_ -1
     x47 c_u_x2804_ 1
     x47 c_u_x2812_ 1
     x47 c_u_x2813_ 1
     x47 c_u_x2817_ 1
     x47 c_u_x2818_ 1
     x47 c_u_x2820_ 1
     x48 c_e_x2441_ -1
     x48 c_u_x2586_ -1
     x48 c_u_x2813_ 1
     x48 c_u_x2818_ 1
     x49 c_e_x2441_ -1
     x49 c_u_x2587_ -1
     x49 c_u_x2805_ 1
     x50 c_e_x2441_ -1
     x50 c_u_x2588_ -1
     x50 c_u_x2806_ 1
     x50 c_u_x2809_ 1
     x50 c_u_x2814_ 1
     x51 c_e_x2441_ -1
     x51 c_u_x2607_ -1
     x51 c_u_x2807_ 1
     x51 c_u_x2812_ 1
     x51 c_u_x2813_ 1
     x51 c_u_x2818_ 1
     x52 c_e_x2441_ -1
     x52 c_u_x2608_ -1
     x52 c_u_x2808_ 1
     x52 c_u_x2809_ 1
     x52 c_u_x2813_ 1
     x53 c_e_x2442_ -1
     x53 c_u_x2564_ -1
     x53 c_u_x2809_ 1
     x53 c_u_x2822_ 1
     x53 c_u_x2823_ 1
     x53 c_u_x2824_ 1
     x53 c_u_x2826_ 1
     x53 c_u_x2827_ 1
     x53 c_u_x2828_ 1
     x53 c_u_x2829_ 1
     x53 c_u_x2830_ 1
     x53 c_u_x2843_ 1
     x54 c_e_x2442_ -1
     x54 c_u_x2565_ -1
     x54 c_u_x2810_ 1
     x54 c_u_x2823_ 1
     x54 c_u_x2824_ 1
     x54 c_u_x2827_ 1
     x54 c_u_x2828_ 1
     x54 c_u_x2830_ 1
     x55 c_e_x2442_ -1
     x55 c_u_x2566_ -1
     x55 c_u_x2811_ 1
     x55 c_u_x2824_ 1
     x55 c_u_x2828_ 1
     x56 c_e_x2442_ -1
     x56 c_u_x2567_ -1
     x56 c_u_x2812_ 1
     x57 c_e_x2442_ -1
     x57 c_u_x2568_ -1
     x57 c_u_x2813_ 1
     x57 c_u_x2821_ 1
     x57 c_u_x2825_ 1
     x57 c_u_x2829_ 1
     x58 c_e_x2442_ -1
     x58 c_u_x2585_ -1
     x58 c_u_x2814_ 1
     x58 c_u_x2822_ 1
     x58 c_u_x2823_ 1
     x58 c_u_x2824_ 1
     x58 c_u_x2826_ 1
     x58 c_u_x2827_ 1
     x58 c_u_x2828_ 1
     x58 c_u_x2830_ 1
     x58 c_u_x2843_ 1
     x59 c_e_x2442_ -1
     x59 c_u_x2586_ -1
     x59 c_u_x2815_ 1
     x59 c_u_x2823_ 1
     x59 c_u_x2824_ 1
     x59 c_u_x2827_ 1
     x59 c_u_x2828_ 1
     x60 c_e_x2442_ -1
     x60 c_u_x2587_ -1
     x60 c_u_x2816_ 1
     x60 c_u_x2824_ 1
     x60 c_u_x2828_ 1
     x61 c_e_x2442_ -1
     x61 c_u_x2588_ -1
     x61 c_u_x2817_ 1
     x62 c_e_x2442_ -1
     x62 c_u_x2589_ -1
     x62 c_u_x2818_ 1
     x62 c_u_x2821_ 1
     x62 c_u_x2825_ 1
     x63 c_e_x2442_ -1
     x63 c_u_x2608_ -1
     x63 c_u_x2819_ 1
     x63 c_u_x2823_ 1
     x63 c_u_x2824_ 1
     x63 c_u_x2828_ 1
     x64 c_e_x2442_ -1
     x64 c_u_x2609_ -1
     x64 c_u_x2820_ 1
     x64 c_u_x2821_ 1
     x64 c_u_x2824_ 1
     x65 c_e_x2443_ -1
     x65 c_u_x2565_ -1
     x65 c_u_x2821_ 1
     x65 c_u_x2835_ 1
     x65 c_u_x2836_ 1
     x65 c_u_x2837_ 1
     x65 c_u_x2839_ 1
     x65 c_u_x2840_ 1
     x65 c_u_x2841_ 1
     x65 c_u_x2842_ 1
     x66 c_e_x2443_ -1
     x66 c_u_x2566_ -1
     x66 c_u_x2836_ 1
     x66 c_u_x2837_ 1
     x66 c_u_x2840_ 1
     x66 c_u_x2842_ 1
     x67 c_e_x2443_ -1
     x67 c_u_x2567_ -1
     x67 c_u_x2822_ 1
     x67 c_u_x2837_ 1
     x68 c_e_x2443_ -1
     x68 c_u_x2568_ -1
     x68 c_u_x2823_ 1
     x68 c_u_x2833_ 1
     x69 c_e_x2443_ -1
     x69 c_u_x2569_ -1
     x69 c_u_x2824_ 1
     x69 c_u_x2831_ 1
     x69 c_u_x2833_ 1
     x69 c_u_x2834_ 1
     x69 c_u_x2838_ 1
     x69 c_u_x2841_ 1
     x70 c_e_x2443_ -1
     x70 c_u_x2586_ -1
     x70 c_u_x2825_ 1
     x70 c_u_x2835_ 1
     x70 c_u_x2836_ 1
     x70 c_u_x2837_ 1
     x70 c_u_x2839_ 1
     x70 c_u_x2840_ 1
     x70 c_u_x2842_ 1
     x71 c_e_x2443_ -1
     x71 c_u_x2587_ -1
     x71 c_u_x2836_ 1
     x71 c_u_x2837_ 1
     x71 c_u_x2840_ 1
     x72 c_e_x2443_ -1
     x72 c_u_x2588_ -1
     x72 c_u_x2826_ 1
     x72 c_u_x2837_ 1
     x73 c_e_x2443_ -1
     x73 c_u_x2589_ -1
     x73 c_u_x2827_ 1
     x73 c_u_x2833_ 1
     x74 c_e_x2443_ -1
     x74 c_u_x2590_ -1
     x74 c_u_x2828_ 1
     x74 c_u_x2832_ 1
     x74 c_u_x2833_ 1
     x74 c_u_x2834_ 1
     x74 c_u_x2838_ 1
     x75 c_e_x2443_ -1
     x75 c_u_x2608_ -1
     x75 c_u_x2829_ 1
     x75 c_u_x2835_ 1
     x75 c_u_x2836_ 1
     x75 c_u_x2837_ 1
     x75 c_u_x2840_ 1
     x76 c_e_x2443_ -1
     x76 c_u_x2609_ -1
     x76 c_u_x2830_ 1
     x76 c_u_x2833_ 1
     x76 c_u_x2836_ 1
     x76 c_u_x2837_ 1
     x77 c_e_x2444_ -1
     x77 c_u_x2565_ -1
     x77 c_u_x2833_ 1
     x77 c_u_x2846_ 1
     x77 c_u_x2847_ 1
     x77 c_u_x2848_ 1
     x77 c_u_x2851_ 1
     x77 c_u_x2852_ 1
     x77 c_u_x2853_ 1
     x77 c_u_x2854_ 1
     x77 c_u_x2855_ 1
     x77 c_u_x2866_ 1
     x77 c_u_x2867_ 1
     x78 c_e_x2444_ -1
     x78 c_u_x2566_ -1
     x78 c_u_x2834_ 1
     x78 c_u_x2847_ 1
     x78 c_u_x2848_ 1
     x78 c_u_x2852_ 1
     x78 c_u_x2853_ 1
     x78 c_u_x2854_ 1
     x78 c_u_x2855_ 1
     x79 c_e_x2444_ -1
     x79 c_u_x2567_ -1
     x79 c_u_x2848_ 1
     x79 c_u_x2853_ 1
     x79 c_u_x2855_ 1
     x80 c_e_x2444_ -1
     x80 c_u_x2568_ -1
     x80 c_u_x2835_ 1
     x81 c_e_x2444_ -1
     x81 c_u_x2569_ -1
     x81 c_u_x2836_ 1
     x81 c_u_x2844_ 1
     x81 c_u_x2849_ 1
     x82 c_e_x2444_ -1
     x82 c_u_x2570_ -1
     x82 c_u_x2837_ 1
     x82 c_u_x2843_ 1
     x82 c_u_x2844_ 1
     x82 c_u_x2845_ 1
     x82 c_u_x2849_ 1
     x82 c_u_x2850_ 1
     x82 c_u_x2854_ 1
     x83 c_e_x2444_ -1
     x83 c_u_x2587_ -1
     x83 c_u_x2838_ 1
     x83 c_u_x2847_ 1
     x83 c_u_x2848_ 1
     x83 c_u_x2852_ 1
     x83 c_u_x2853_ 1
     x83 c_u_x2855_ 1
     x84 c_e_x2444_ -1
     x84 c_u_x2588_ -1
     x84 c_u_x2848_ 1
     x84 c_u_x2853_ 1
     x85 c_e_x2444_ -1
     x85 c_u_x2589_ -1
     x85 c_u_x2839_ 1
     x86 c_e_x2444_ -1
     x86 c_u_x2590_ -1
     x86 c_u_x2840_ 1
     x86 c_u_x2844_ 1
     x86 c_u_x2849_ 1
     x87 c_e_x2444_ -1
     x87 c_u_x2609_ -1
     x87 c_u_x2841_ 1
     x87 c_u_x2847_ 1
     x87 c_u_x2848_ 1
     x87 c_u_x2853_ 1
     x88 c_e_x2444_ -1
     x88 c_u_x2610_ -1
     x88 c_u_x2842_ 1
     x88 c_u_x2844_ 1
     x88 c_u_x2848_ 1
     x89 c_e_x2445_ -1
     x89 c_u_x2566_ -1
     x89 c_u_x2844_ 1
     x89 c_u_x2857_ 1
     x89 c_u_x2858_ 1
     x89 c_u_x2859_ 1
     x89 c_u_x2861_ 1
     x89 c_u_x2862_ 1
     x89 c_u_x2863_ 1
     x89 c_u_x2864_ 1
     x89 c_u_x2865_ 1
     x89 c_u_x2878_ 1
     x90 c_e_x2445_ -1
     x90 c_u_x2567_ -1
     x90 c_u_x2845_ 1
     x90 c_u_x2858_ 1
     x90 c_u_x2859_ 1
     x90 c_u_x2862_ 1
     x90 c_u_x2863_ 1
     x90 c_u_x2865_ 1
     x91 c_e_x2445_ -1
     x91 c_u_x2568_ -1
     x91 c_u_x2846_ 1
     x91 c_u_x2859_ 1
     x91 c_u_x2863_ 1
     x92 c_e_x2445_ -1
     x92 c_u_x2569_ -1
     x92 c_u_x2847_ 1
     x93 c_e_x2445_ -1
     x93 c_u_x2570_ -1
     x93 c_u_x2848_ 1
     x93 c_u_x2856_ 1
     x93 c_u_x2860_ 1
     x93 c_u_x2864_ 1
     x94 c_e_x2445_ -1
     x94 c_u_x2587_ -1
     x94 c_u_x2849_ 1
     x94 c_u_x2857_ 1
     x94 c_u_x2858_ 1
     x94 c_u_x2859_ 1
     x94 c_u_x2861_ 1
     x94 c_u_x2862_ 1
     x94 c_u_x2863_ 1
     x94 c_u_x2865_ 1
     x94 c_u_x2878_ 1
     x95 c_e_x2445_ -1
     x95 c_u_x2588_ -1
     x95 c_u_x2850_ 1
     x95 c_u_x2858_ 1
     x95 c_u_x2859_ 1
     x95 c_u_x2862_ 1
     x95 c_u_x2863_ 1
     x96 c_e_x2445_ -1
     x96 c_u_x2589_ -1
     x96 c_u_x2851_ 1
     x96 c_u_x2859_ 1
     x96 c_u_x2863_ 1
     x97 c_e_x2445_ -1
     x97 c_u_x2590_ -1
     x97 c_u_x2852_ 1
     x98 c_e_x2445_ -1
     x98 c_u_x2591_ -1
     x98 c_u_x2853_ 1
     x98 c_u_x2856_ 1
     x98 c_u_x2860_ 1
     x99 c_e_x2445_ -1
     x99 c_u_x2610_ -1
     x99 c_u_x2854_ 1
     x99 c_u_x2858_ 1
     x99 c_u_x2859_ 1
     x99 c_u_x2863_ 1
     x100 c_e_x2445_ -1
     x100 c_u_x2611_ -1
     x100 c_u_x2855_ 1
     x100 c_u_x2856_ 1
     x100 c_u_x2859_ 1
     x101 c_e_x2446_ -1
     x101 c_u_x2567_ -1
     x101 c_u_x2856_ 1
     x101 c_u_x2870_ 1
     x101 c_u_x2871_ 1
     x101 c_u_x2872_ 1
     x101 c_u_x2874_ 1
     x101 c_u_x2875_ 1
     x101 c_u_x2876_ 1
     x101 c_u_x2877_ 1
     x101 c_u_x3057_ 1
     x101 c_u_x3058_ 1
     x101 c_u_x3061_ 1
     x101 c_u_x3062_ 1
     x101 c_u_x3065_ 1
     x101 c_u_x3066_ 1
     x102 c_e_x2446_ -1
     x102 c_u_x2568_ -1
     x102 c_u_x2871_ 1
     x102 c_u_x2872_ 1
     x102 c_u_x2875_ 1
     x102 c_u_x2877_ 1
     x102 c_u_x3058_ 1
     x102 c_u_x3062_ 1
     x102 c_u_x3066_ 1
     x103 c_e_x2446_ -1
     x103 c_u_x2569_ -1
     x103 c_u_x2857_ 1
     x103 c_u_x2872_ 1
     x103 c_u_x3063_ 1
     x104 c_e_x2446_ -1
     x104 c_u_x2570_ -1
     x104 c_u_x2858_ 1
     x104 c_u_x2868_ 1
     x104 c_u_x3055_ 1
     x104 c_u_x3059_ 1
     x104 c_u_x3063_ 1
     x104 c_u_x3064_ 1
     x105 c_e_x2446_ -1
     x105 c_u_x2571_ -1
     x105 c_u_x2859_ 1
     x105 c_u_x2866_ 1
     x105 c_u_x2868_ 1
     x105 c_u_x2869_ 1
     x105 c_u_x2873_ 1
     x105 c_u_x2876_ 1
     x105 c_u_x3055_ 1
     x105 c_u_x3056_ 1
     x105 c_u_x3059_ 1
     x105 c_u_x3060_ 1
     x105 c_u_x3063_ 1
     x105 c_u_x3064_ 1
     x105 c_u_x3065_ 1
     x106 c_e_x2446_ -1
     x106 c_u_x2588_ -1
     x106 c_u_x2860_ 1
     x106 c_u_x2870_ 1
     x106 c_u_x2871_ 1
     x106 c_u_x2872_ 1
     x106 c_u_x2874_ 1
     x106 c_u_x2875_ 1
     x106 c_u_x2877_ 1
     x106 c_u_x3057_ 1
     x106 c_u_x3058_ 1
     x106 c_u_x3061_ 1
     x106 c_u_x3062_ 1
     x106 c_u_x3066_ 1
     x107 c_e_x2446_ -1
     x107 c_u_x2589_ -1
     x107 c_u_x2871_ 1
     x107 c_u_x2872_ 1
     x107 c_u_x2875_ 1
     x107 c_u_x3058_ 1
     x107 c_u_x3062_ 1
     x108 c_e_x2446_ -1
     x108 c_u_x2590_ -1
     x108 c_u_x2861_ 1
     x108 c_u_x2872_ 1
     x109 c_e_x2446_ -1
     x109 c_u_x2591_ -1
     x109 c_u_x2862_ 1
     x109 c_u_x2868_ 1
     x109 c_u_x3055_ 1
     x109 c_u_x3059_ 1
     x109 c_u_x3063_ 1
     x110 c_e_x2446_ -1
     x110 c_u_x2592_ -1
     x110 c_u_x2863_ 1
     x110 c_u_x2867_ 1
     x110 c_u_x2868_ 1
     x110 c_u_x2869_ 1
     x110 c_u_x2873_ 1
     x110 c_u_x3055_ 1
     x110 c_u_x3056_ 1
     x110 c_u_x3059_ 1
     x110 c_u_x3060_ 1
     x110 c_u_x3063_ 1
     x110 c_u_x3064_ 1
     x111 c_e_x2446_ -1
     x111 c_u_x2610_ -1
     x111 c_u_x2864_ 1
     x111 c_u_x2870_ 1
     x111 c_u_x2871_ 1
     x111 c_u_x2872_ 1
     x111 c_u_x2875_ 1
     x111 c_u_x3057_ 1
     x111 c_u_x3058_ 1
     x111 c_u_x3062_ 1
     x112 c_e_x2446_ -1
     x112 c_u_x2611_ -1
     x112 c_u_x2865_ 1
     x112 c_u_x2868_ 1
     x112 c_u_x2871_ 1
     x112 c_u_x2872_ 1
     x112 c_u_x3055_ 1
     x112 c_u_x3058_ 1
     x113 c_e_x2447_ -1
     x113 c_u_x2567_ -1
     x113 c_u_x2868_ 1
     x113 c_u_x2881_ 1
     x113 c_u_x2882_ 1
     x113 c_u_x2883_ 1
     x113 c_u_x2886_ 1
     x113 c_u_x2887_ 1
     x113 c_u_x2888_ 1
     x113 c_u_x2889_ 1
     x113 c_u_x2890_ 1
     x113 c_u_x2901_ 1
     x113 c_u_x2902_ 1
     x114 c_e_x2447_ -1
     x114 c_u_x2568_ -1
     x114 c_u_x2869_ 1
     x114 c_u_x2882_ 1
     x114 c_u_x2883_ 1
     x114 c_u_x2887_ 1
     x114 c_u_x2888_ 1
     x114 c_u_x2889_ 1
     x114 c_u_x2890_ 1
     x115 c_e_x2447_ -1
     x115 c_u_x2569_ -1
     x115 c_u_x2883_ 1
     x115 c_u_x2888_ 1
     x115 c_u_x2890_ 1
     x116 c_e_x2447_ -1
     x116 c_u_x2570_ -1
     x116 c_u_x2870_ 1
     x117 c_e_x2447_ -1
     x117 c_u_x2571_ -1
     x117 c_u_x2871_ 1
     x117 c_u_x2879_ 1
     x117 c_u_x2884_ 1
     x118 c_e_x2447_ -1
     x118 c_u_x2572_ -1
     x118 c_u_x2872_ 1
     x118 c_u_x2878_ 1
     x118 c_u_x2879_ 1
     x118 c_u_x2880_ 1
     x118 c_u_x2884_ 1
     x118 c_u_x2885_ 1
     x118 c_u_x2889_ 1
     x119 c_e_x2447_ -1
     x119 c_u_x2589_ -1
     x119 c_u_x2873_ 1
     x119 c_u_x2882_ 1
     x119 c_u_x2883_ 1
     x119 c_u_x2887_ 1
     x119 c_u_x2888_ 1
     x119 c_u_x2890_ 1
     x120 c_e_x2447_ -1
     x120 c_u_x2590_ -1
     x120 c_u_x2883_ 1
     x120 c_u_x2888_ 1
     x121 c_e_x2447_ -1
     x121 c_u_x2591_ -1
     x121 c_u_x2874_ 1
     x122 c_e_x2447_ -1
     x122 c_u_x2592_ -1
     x122 c_u_x2875_ 1
     x122 c_u_x2879_ 1
     x122 c_u_x2884_ 1
     x123 c_e_x2447_ -1
     x123 c_u_x2611_ -1
     x123 c_u_x2876_ 1
     x123 c_u_x2882_ 1
     x123 c_u_x2883_ 1
     x123 c_u_x2888_ 1
     x124 c_e_x2447_ -1
     x124 c_u_x2612_ -1
     x124 c_u_x2877_ 1
     x124 c_u_x2879_ 1
     x124 c_u_x2883_ 1
     x125 c_e_x2449_ -1
     x125 c_u_x2568_ -1
     x125 c_u_x2879_ 1
     x125 c_u_x2892_ 1
     x125 c_u_x2893_ 1
     x125 c_u_x2894_ 1
     x125 c_u_x2896_ 1
     x125 c_u_x2897_ 1
     x125 c_u_x2898_ 1
     x125 c_u_x2899_ 1
     x125 c_u_x2900_ 1
     x125 c_u_x2913_ 1
     x126 c_e_x2449_ -1
     x126 c_u_x2569_ -1
     x126 c_u_x2880_ 1
     x126 c_u_x2893_ 1
     x126 c_u_x2894_ 1
     x126 c_u_x2897_ 1
     x126 c_u_x2898_ 1
     x126 c_u_x2900_ 1
     x127 c_e_x2449_ -1
     x127 c_u_x2570_ -1
     x127 c_u_x2881_ 1
     x127 c_u_x2894_ 1
     x127 c_u_x2898_ 1
     x128 c_e_x2449_ -1
     x128 c_u_x2571_ -1
     x128 c_u_x2882_ 1
     x129 c_e_x2449_ -1
     x129 c_u_x2572_ -1
     x129 c_u_x2883_ 1
     x129 c_u_x2891_ 1
     x129 c_u_x2895_ 1
     x129 c_u_x2899_ 1
     x130 c_e_x2449_ -1
     x130 c_u_x2589_ -1
     x130 c_u_x2884_ 1
     x130 c_u_x2892_ 1
     x130 c_u_x2893_ 1
     x130 c_u_x2894_ 1
     x130 c_u_x2896_ 1
     x130 c_u_x2897_ 1
     x130 c_u_x2898_ 1
     x130 c_u_x2900_ 1
     x130 c_u_x2913_ 1
     x131 c_e_x2449_ -1
     x131 c_u_x2590_ -1
     x131 c_u_x2885_ 1
     x131 c_u_x2893_ 1
     x131 c_u_x2894_ 1
     x131 c_u_x2897_ 1
     x131 c_u_x2898_ 1
     x132 c_e_x2449_ -1
     x132 c_u_x2591_ -1
     x132 c_u_x2886_ 1
     x132 c_u_x2894_ 1
     x132 c_u_x2898_ 1
     x133 c_e_x2449_ -1
     x133 c_u_x2592_ -1
     x133 c_u_x2887_ 1
     x134 c_e_x2449_ -1
     x134 c_u_x2593_ -1
     x134 c_u_x2888_ 1
     x134 c_u_x2891_ 1
     x134 c_u_x2895_ 1
     x135 c_e_x2449_ -1
     x135 c_u_x2612_ -1
     x135 c_u_x2889_ 1
     x135 c_u_x2893_ 1
     x135 c_u_x2894_ 1
     x135 c_u_x2898_ 1
     x136 c_e_x2449_ -1
     x136 c_u_x2613_ -1
     x136 c_u_x2770_ -1
     x136 c_u_x2890_ 1
     x136 c_u_x2891_ 1
     x136 c_u_x2894_ 1
     x137 c_e_x2451_ -1
     x137 c_u_x2569_ -1
     x137 c_u_x2891_ 1
     x137 c_u_x2905_ 1
     x137 c_u_x2906_ 1
     x137 c_u_x2907_ 1
     x137 c_u_x2909_ 1
     x137 c_u_x2910_ 1
     x137 c_u_x2911_ 1
     x137 c_u_x2912_ 1
     x138 c_e_x2451_ -1
     x138 c_u_x2570_ -1
     x138 c_u_x2906_ 1
     x138 c_u_x2907_ 1
     x138 c_u_x2910_ 1
     x138 c_u_x2912_ 1
     x139 c_e_x2451_ -1
     x139 c_u_x2571_ -1
     x139 c_u_x2892_ 1
     x139 c_u_x2907_ 1
     x140 c_e_x2451_ -1
     x140 c_u_x2572_ -1
     x140 c_u_x2893_ 1
     x140 c_u_x2903_ 1
     x141 c_e_x2451_ -1
     x141 c_u_x2573_ -1
     x141 c_u_x2894_ 1
     x141 c_u_x2901_ 1
     x141 c_u_x2903_ 1
     x141 c_u_x2904_ 1
     x141 c_u_x2908_ 1
     x141 c_u_x2911_ 1
     x142 c_e_x2451_ -1
     x142 c_u_x2590_ -1
     x142 c_u_x2895_ 1
     x142 c_u_x2905_ 1
     x142 c_u_x2906_ 1
     x142 c_u_x2907_ 1
     x142 c_u_x2909_ 1
     x142 c_u_x2910_ 1
     x142 c_u_x2912_ 1
     x143 c_e_x2451_ -1
     x143 c_u_x2591_ -1
     x143 c_u_x2906_ 1
     x143 c_u_x2907_ 1
     x143 c_u_x2910_ 1
     x144 c_e_x2451_ -1
     x144 c_u_x2592_ -1
     x144 c_u_x2896_ 1
     x144 c_u_x2907_ 1
     x145 c_e_x2451_ -1
     x145 c_u_x2593_ -1
     x145 c_u_x2897_ 1
     x145 c_u_x2903_ 1
     x146 c_e_x2451_ -1
     x146 c_u_x2594_ -1
     x146 c_u_x2898_ 1
     x146 c_u_x2902_ 1
     x146 c_u_x2903_ 1
     x146 c_u_x2904_ 1
     x146 c_u_x2908_ 1
     x147 c_e_x2451_ -1
     x147 c_u_x2612_ -1
     x147 c_u_x2899_ 1
     x147 c_u_x2905_ 1
     x147 c_u_x2906_ 1
     x147 c_u_x2907_ 1
     x147 c_u_x2910_ 1
     x148 c_e_x2451_ -1
     x148 c_u_x2613_ -1
     x148 c_u_x2770_ -1
     x148 c_u_x2900_ 1
     x148 c_u_x2903_ 1
     x148 c_u_x2906_ 1
     x148 c_u_x2907_ 1
     x149 c_e_x2453_ -1
     x149 c_u_x2569_ -1
     x149 c_u_x2903_ 1
     x149 c_u_x2916_ 1
     x149 c_u_x2917_ 1
     x149 c_u_x2918_ 1
     x149 c_u_x2921_ 1
     x149 c_u_x2922_ 1
     x149 c_u_x2923_ 1
     x149 c_u_x2924_ 1
     x149 c_u_x2925_ 1
     x149 c_u_x2936_ 1
     x149 c_u_x2937_ 1
     x150 c_e_x2453_ -1
     x150 c_u_x2570_ -1
     x150 c_u_x2904_ 1
     x150 c_u_x2917_ 1
     x150 c_u_x2918_ 1
     x150 c_u_x2922_ 1
     x150 c_u_x2923_ 1
     x150 c_u_x2924_ 1
     x150 c_u_x2925_ 1
     x151 c_e_x2453_ -1
     x151 c_u_x2571_ -1
     x151 c_u_x2918_ 1
     x151 c_u_x2923_ 1
     x151 c_u_x2925_ 1
     x152 c_e_x2453_ -1
     x152 c_u_x2572_ -1
     x152 c_u_x2905_ 1
     x153 c_e_x2453_ -1
     x153 c_u_x2573_ -1
     x153 c_u_x2906_ 1
     x153 c_u_x2914_ 1
     x153 c_u_x2919_ 1
     x154 c_e_x2453_ -1
     x154 c_u_x2574_ -1
     x154 c_u_x2907_ 1
     x154 c_u_x2913_ 1
     x154 c_u_x2914_ 1
     x154 c_u_x2915_ 1
     x154 c_u_x2919_ 1
     x154 c_u_x2920_ 1
     x154 c_u_x2924_ 1
     x155 c_e_x2453_ -1
     x155 c_u_x2591_ -1
     x155 c_u_x2908_ 1
     x155 c_u_x2917_ 1
     x155 c_u_x2918_ 1
     x155 c_u_x2922_ 1
     x155 c_u_x2923_ 1
     x155 c_u_x2925_ 1
     x156 c_e_x2453_ -1
     x156 c_u_x2592_ -1
     x156 c_u_x2918_ 1
     x156 c_u_x2923_ 1
     x157 c_e_x2453_ -1
     x157 c_u_x2593_ -1
     x157 c_u_x2909_ 1
     x158 c_e_x2453_ -1
     x158 c_u_x2594_ -1
     x158 c_u_x2910_ 1
     x158 c_u_x2914_ 1
     x158 c_u_x2919_ 1
     x159 c_e_x2453_ -1
     x159 c_u_x2613_ -1
     x159 c_u_x2770_ -1
     x159 c_u_x2911_ 1
     x159 c_u_x2917_ 1
     x159 c_u_x2918_ 1
     x159 c_u_x2923_ 1
     x160 c_e_x2453_ -1
     x160 c_u_x2614_ -1
     x160 c_u_x2912_ 1
     x160 c_u_x2914_ 1
     x160 c_u_x2918_ 1
     x161 c_e_x2455_ -1
     x161 c_u_x2570_ -1
     x161 c_u_x2914_ 1
     x161 c_u_x2927_ 1
     x161 c_u_x2928_ 1
     x161 c_u_x2929_ 1
     x161 c_u_x2931_ 1
     x161 c_u_x2932_ 1
     x161 c_u_x2933_ 1
     x161 c_u_x2934_ 1
     x161 c_u_x2935_ 1
     x161 c_u_x2948_ 1
     x162 c_e_x2455_ -1
     x162 c_u_x2571_ -1
     x162 c_u_x2915_ 1
     x162 c_u_x2928_ 1
     x162 c_u_x2929_ 1
     x162 c_u_x2932_ 1
     x162 c_u_x2933_ 1
     x162 c_u_x2935_ 1
     x163 c_e_x2455_ -1
     x163 c_u_x2572_ -1
     x163 c_u_x2916_ 1
     x163 c_u_x2929_ 1
     x163 c_u_x2933_ 1
     x164 c_e_x2455_ -1
     x164 c_u_x2573_ -1
     x164 c_u_x2917_ 1
     x165 c_e_x2455_ -1
     x165 c_u_x2574_ -1
     x165 c_u_x2918_ 1
     x165 c_u_x2926_ 1
     x165 c_u_x2930_ 1
     x165 c_u_x2934_ 1
     x166 c_e_x2455_ -1
     x166 c_u_x2591_ -1
     x166 c_u_x2919_ 1
     x166 c_u_x2927_ 1
     x166 c_u_x2928_ 1
     x166 c_u_x2929_ 1
     x166 c_u_x2931_ 1
     x166 c_u_x2932_ 1
     x166 c_u_x2933_ 1
     x166 c_u_x2935_ 1
     x166 c_u_x2948_ 1
     x167 c_e_x2455_ -1
     x167 c_u_x2592_ -1
     x167 c_u_x2920_ 1
     x167 c_u_x2928_ 1
     x167 c_u_x2929_ 1
     x167 c_u_x2932_ 1
     x167 c_u_x2933_ 1
     x168 c_e_x2455_ -1
     x168 c_u_x2593_ -1
     x168 c_u_x2921_ 1
     x168 c_u_x2929_ 1
     x168 c_u_x2933_ 1
     x169 c_e_x2455_ -1
     x169 c_u_x2594_ -1
     x169 c_u_x2922_ 1
     x170 c_e_x2455_ -1
     x170 c_u_x2595_ -1
     x170 c_u_x2923_ 1
     x170 c_u_x2926_ 1
     x170 c_u_x2930_ 1
     x171 c_e_x2455_ -1
     x171 c_u_x2614_ -1
     x171 c_u_x2924_ 1
     x171 c_u_x2928_ 1
     x171 c_u_x2929_ 1
     x171 c_u_x2933_ 1
     x172 c_e_x2455_ -1
     x172 c_u_x2615_ -1
     x172 c_u_x2925_ 1
     x172 c_u_x2926_ 1
     x172 c_u_x2929_ 1
     x173 c_e_x2457_ -1
     x173 c_u_x2571_ -1
     x173 c_u_x2926_ 1
     x173 c_u_x2940_ 1
     x173 c_u_x2941_ 1
     x173 c_u_x2942_ 1
     x173 c_u_x2944_ 1
     x173 c_u_x2945_ 1
     x173 c_u_x2946_ 1
     x173 c_u_x2947_ 1
     x174 c_e_x2457_ -1
     x174 c_u_x2572_ -1
     x174 c_u_x2941_ 1
     x174 c_u_x2942_ 1
     x174 c_u_x2945_ 1
     x174 c_u_x2947_ 1
     x175 c_e_x2457_ -1
     x175 c_u_x2573_ -1
     x175 c_u_x2927_ 1
     x175 c_u_x2942_ 1
     x176 c_e_x2457_ -1
     x176 c_u_x2574_ -1
     x176 c_u_x2928_ 1
     x176 c_u_x2938_ 1
     x177 c_e_x2457_ -1
     x177 c_u_x2575_ -1
     x177 c_u_x2929_ 1
     x177 c_u_x2936_ 1
     x177 c_u_x2938_ 1
     x177 c_u_x2939_ 1
     x177 c_u_x2943_ 1
     x177 c_u_x2946_ 1
     x178 c_e_x2457_ -1
     x178 c_u_x2592_ -1
     x178 c_u_x2930_ 1
     x178 c_u_x2940_ 1
     x178 c_u_x2941_ 1
     x178 c_u_x2942_ 1
     x178 c_u_x2944_ 1
     x178 c_u_x2945_ 1
     x178 c_u_x2947_ 1
     x179 c_e_x2457_ -1
     x179 c_u_x2593_ -1
     x179 c_u_x2941_ 1
     x179 c_u_x2942_ 1
     x179 c_u_x2945_ 1
     x180 c_e_x2457_ -1
     x180 c_u_x2594_ -1
     x180 c_u_x2931_ 1
     x180 c_u_x2942_ 1
     x181 c_e_x2457_ -1
     x181 c_u_x2595_ -1
     x181 c_u_x2932_ 1
     x181 c_u_x2938_ 1
     x182 c_e_x2457_ -1
     x182 c_u_x2596_ -1
     x182 c_u_x2933_ 1
     x182 c_u_x2937_ 1
     x182 c_u_x2938_ 1
     x182 c_u_x2939_ 1
     x182 c_u_x2943_ 1
     x183 c_e_x2457_ -1
     x183 c_u_x2614_ -1
     x183 c_u_x2934_ 1
     x183 c_u_x2940_ 1
     x183 c_u_x2941_ 1
     x183 c_u_x2942_ 1
     x183 c_u_x2945_ 1
     x184 c_e_x2457_ -1
     x184 c_u_x2615_ -1
     x184 c_u_x2935_ 1
     x184 c_u_x2938_ 1
     x184 c_u_x2941_ 1
     x184 c_u_x2942_ 1
     x185 c_e_x2459_ -1
     x185 c_u_x2571_ -1
     x185 c_u_x2938_ 1
     x185 c_u_x2951_ 1
     x185 c_u_x2952_ 1
     x185 c_u_x2953_ 1
     x185 c_u_x2956_ 1
     x185 c_u_x2957_ 1
     x185 c_u_x2958_ 1
     x185 c_u_x2959_ 1
     x185 c_u_x2960_ 1
     x185 c_u_x2971_ 1
     x185 c_u_x2972_ 1
     x186 c_e_x2459_ -1
     x186 c_u_x2572_ -1
     x186 c_u_x2939_ 1
     x186 c_u_x2952_ 1
     x186 c_u_x2953_ 1
     x186 c_u_x2957_ 1
     x186 c_u_x2958_ 1
     x186 c_u_x2959_ 1
     x186 c_u_x2960_ 1
     x187 c_e_x2459_ -1
     x187 c_u_x2573_ -1
     x187 c_u_x2953_ 1
     x187 c_u_x2958_ 1
     x187 c_u_x2960_ 1
     x188 c_e_x2459_ -1
     x188 c_u_x2574_ -1
     x188 c_u_x2940_ 1
     x189 c_e_x2459_ -1
     x189 c_u_x2575_ -1
     x189 c_u_x2941_ 1
     x189 c_u_x2949_ 1
     x189 c_u_x2954_ 1
     x190 c_e_x2459_ -1
     x190 c_u_x2576_ -1
     x190 c_u_x2942_ 1
     x190 c_u_x2948_ 1
     x190 c_u_x2949_ 1
     x190 c_u_x2950_ 1
     x190 c_u_x2954_ 1
     x190 c_u_x2955_ 1
     x190 c_u_x2959_ 1
     x191 c_e_x2459_ -1
     x191 c_u_x2593_ -1
     x191 c_u_x2943_ 1
     x191 c_u_x2952_ 1
     x191 c_u_x2953_ 1
     x191 c_u_x2957_ 1
     x191 c_u_x2958_ 1
     x191 c_u_x2960_ 1
     x192 c_e_x2459_ -1
     x192 c_u_x2594_ -1
     x192 c_u_x2953_ 1
     x192 c_u_x2958_ 1
     x193 c_e_x2459_ -1
     x193 c_u_x2595_ -1
     x193 c_u_x2944_ 1
     x194 c_e_x2459_ -1
     x194 c_u_x2596_ -1
     x194 c_u_x2945_ 1
     x194 c_u_x2949_ 1
     x194 c_u_x2954_ 1
     x195 c_e_x2459_ -1
     x195 c_u_x2615_ -1
     x195 c_u_x2946_ 1
     x195 c_u_x2952_ 1
     x195 c_u_x2953_ 1
     x195 c_u_x2958_ 1
     x196 c_e_x2459_ -1
     x196 c_u_x2616_ -1
     x196 c_u_x2947_ 1
     x196 c_u_x2949_ 1
     x196 c_u_x2953_ 1
     x197 c_e_x2461_ -1
     x197 c_u_x2572_ -1
     x197 c_u_x2949_ 1
     x197 c_u_x2962_ 1
     x197 c_u_x2963_ 1
     x197 c_u_x2964_ 1
     x197 c_u_x2966_ 1
     x197 c_u_x2967_ 1
     x197 c_u_x2968_ 1
     x197 c_u_x2969_ 1
     x197 c_u_x2970_ 1
     x197 c_u_x2983_ 1
     x197 c_u_x3045_ 1
     x197 c_u_x3046_ 1
     x197 c_u_x3049_ 1
     x197 c_u_x3050_ 1
     x197 c_u_x3052_ 1
     x197 c_u_x3053_ 1
     x197 c_u_x3054_ 1
     x198 c_e_x2461_ -1
     x198 c_u_x2573_ -1
     x198 c_u_x2950_ 1
     x198 c_u_x2963_ 1
     x198 c_u_x2964_ 1
     x198 c_u_x2967_ 1
     x198 c_u_x2968_ 1
     x198 c_u_x2970_ 1
     x198 c_u_x3046_ 1
     x198 c_u_x3050_ 1
     x198 c_u_x3053_ 1
     x198 c_u_x3054_ 1
     x199 c_e_x2461_ -1
     x199 c_u_x2574_ -1
     x199 c_u_x2951_ 1
     x199 c_u_x2964_ 1
     x199 c_u_x2968_ 1
     x199 c_u_x3054_ 1
     x200 c_e_x2461_ -1
     x200 c_u_x2575_ -1
     x200 c_u_x2952_ 1
     x200 c_u_x3043_ 1
     x200 c_u_x3047_ 1
     x200 c_u_x3051_ 1
     x201 c_e_x2461_ -1
     x201 c_u_x2576_ -1
     x201 c_u_x2953_ 1
     x201 c_u_x2961_ 1
     x201 c_u_x2965_ 1
     x201 c_u_x2969_ 1
     x201 c_u_x3043_ 1
     x201 c_u_x3044_ 1
     x201 c_u_x3047_ 1
     x201 c_u_x3048_ 1
     x201 c_u_x3051_ 1
     x201 c_u_x3052_ 1
     x202 c_e_x2461_ -1
     x202 c_u_x2593_ -1
     x202 c_u_x2954_ 1
     x202 c_u_x2962_ 1
     x202 c_u_x2963_ 1
     x202 c_u_x2964_ 1
     x202 c_u_x2966_ 1
     x202 c_u_x2967_ 1
     x202 c_u_x2968_ 1
     x202 c_u_x2970_ 1
     x202 c_u_x2983_ 1
     x202 c_u_x3045_ 1
     x202 c_u_x3046_ 1
     x202 c_u_x3049_ 1
     x202 c_u_x3050_ 1
     x202 c_u_x3053_ 1
     x202 c_u_x3054_ 1
     x203 c_e_x2461_ -1
     x203 c_u_x2594_ -1
     x203 c_u_x2955_ 1
     x203 c_u_x2963_ 1
     x203 c_u_x2964_ 1
     x203 c_u_x2967_ 1
     x203 c_u_x2968_ 1
     x203 c_u_x3046_ 1
     x203 c_u_x3050_ 1
     x203 c_u_x3054_ 1
     x204 c_e_x2461_ -1
     x204 c_u_x2595_ -1
     x204 c_u_x2956_ 1
     x204 c_u_x2964_ 1
     x204 c_u_x2968_ 1
     x205 c_e_x2461_ -1
     x205 c_u_x2596_ -1
     x205 c_u_x2957_ 1
     x205 c_u_x3043_ 1
     x205 c_u_x3047_ 1
     x206 c_e_x2461_ -1
     x206 c_u_x2597_ -1
     x206 c_u_x2958_ 1
     x206 c_u_x2961_ 1
     x206 c_u_x2965_ 1
     x206 c_u_x3043_ 1
     x206 c_u_x3044_ 1
     x206 c_u_x3047_ 1
     x206 c_u_x3048_ 1
     x206 c_u_x3051_ 1
     x207 c_e_x2461_ -1
     x207 c_u_x2616_ -1
     x207 c_u_x2959_ 1
     x207 c_u_x2963_ 1
     x207 c_u_x2964_ 1
     x207 c_u_x2968_ 1
     x207 c_u_x3043_ 1
     x207 c_u_x3046_ 1
     x208 c_e_x2461_ -1
     x208 c_u_x2617_ -1
     x208 c_u_x2960_ 1
     x208 c_u_x2961_ 1
     x208 c_u_x2964_ 1
     x208 c_u_x3043_ 1
     x208 c_u_x3044_ 1
     x208 c_u_x3047_ 1
     x209 c_e_x2463_ -1
     x209 c_u_x2573_ -1
     x209 c_u_x2961_ 1
     x209 c_u_x2975_ 1
     x209 c_u_x2976_ 1
     x209 c_u_x2977_ 1
     x209 c_u_x2979_ 1
     x209 c_u_x2980_ 1
     x209 c_u_x2981_ 1
     x209 c_u_x2982_ 1
     x210 c_e_x2463_ -1
     x210 c_u_x2574_ -1
     x210 c_u_x2976_ 1
     x210 c_u_x2977_ 1
     x210 c_u_x2980_ 1
     x210 c_u_x2982_ 1
     x211 c_e_x2463_ -1
     x211 c_u_x2575_ -1
     x211 c_u_x2962_ 1
     x211 c_u_x2977_ 1
     x212 c_e_x2463_ -1
     x212 c_u_x2576_ -1
     x212 c_u_x2963_ 1
     x212 c_u_x2973_ 1
     x213 c_e_x2463_ -1
     x213 c_u_x2577_ -1
     x213 c_u_x2964_ 1
     x213 c_u_x2971_ 1
     x213 c_u_x2973_ 1
     x213 c_u_x2974_ 1
     x213 c_u_x2978_ 1
     x213 c_u_x2981_ 1
     x214 c_e_x2463_ -1
     x214 c_u_x2594_ -1
     x214 c_u_x2965_ 1
     x214 c_u_x2975_ 1
     x214 c_u_x2976_ 1
     x214 c_u_x2977_ 1
     x214 c_u_x2979_ 1
     x214 c_u_x2980_ 1
     x214 c_u_x2982_ 1
     x215 c_e_x2463_ -1
     x215 c_u_x2595_ -1
     x215 c_u_x2976_ 1
     x215 c_u_x2977_ 1
     x215 c_u_x2980_ 1
     x216 c_e_x2463_ -1
     x216 c_u_x2596_ -1
     x216 c_u_x2966_ 1
     x216 c_u_x2977_ 1
     x217 c_e_x2463_ -1
     x217 c_u_x2597_ -1
     x217 c_u_x2967_ 1
     x217 c_u_x2973_ 1
     x218 c_e_x2463_ -1
     x218 c_u_x2598_ -1
     x218 c_u_x2968_ 1
     x218 c_u_x2972_ 1
     x218 c_u_x2973_ 1
     x218 c_u_x2974_ 1
     x218 c_u_x2978_ 1
     x219 c_e_x2463_ -1
     x219 c_u_x2616_ -1
     x219 c_u_x2969_ 1
     x219 c_u_x2975_ 1
     x219 c_u_x2976_ 1
     x219 c_u_x2977_ 1
     x219 c_u_x2980_ 1
     x220 c_e_x2463_ -1
     x220 c_u_x2617_ -1
     x220 c_u_x2970_ 1
     x220 c_u_x2973_ 1
     x220 c_u_x2976_ 1
     x220 c_u_x2977_ 1
     x221 c_e_x2465_ -1
     x221 c_u_x2573_ -1
     x221 c_u_x2973_ 1
     x221 c_u_x2986_ 1
     x221 c_u_x2987_ 1
     x221 c_u_x2988_ 1
     x221 c_u_x2991_ 1
     x221 c_u_x2992_ 1
     x221 c_u_x2993_ 1
     x221 c_u_x2994_ 1
     x221 c_u_x2995_ 1
     x221 c_u_x3006_ 1
     x221 c_u_x3007_ 1
     x222 c_e_x2465_ -1
     x222 c_u_x2574_ -1
     x222 c_u_x2974_ 1
     x222 c_u_x2987_ 1
     x222 c_u_x2988_ 1
     x222 c_u_x2992_ 1
     x222 c_u_x2993_ 1
     x222 c_u_x2994_ 1
     x222 c_u_x2995_ 1
     x223 c_e_x2465_ -1
     x223 c_u_x2575_ -1
     x223 c_u_x2988_ 1
     x223 c_u_x2993_ 1
     x223 c_u_x2995_ 1
     x224 c_e_x2465_ -1
     x224 c_u_x2576_ -1
     x224 c_u_x2975_ 1
     x225 c_e_x2465_ -1
     x225 c_u_x2577_ -1
     x225 c_u_x2976_ 1
     x225 c_u_x2984_ 1
     x225 c_u_x2989_ 1
     x226 c_e_x2465_ -1
     x226 c_u_x2579_ -1
     x226 c_u_x2977_ 1
     x226 c_u_x2983_ 1
     x226 c_u_x2984_ 1
     x226 c_u_x2985_ 1
     x226 c_u_x2989_ 1
     x226 c_u_x2990_ 1
     x226 c_u_x2994_ 1
     x227 c_e_x2465_ -1
     x227 c_u_x2595_ -1
     x227 c_u_x2978_ 1
     x227 c_u_x2987_ 1
     x227 c_u_x2988_ 1
     x227 c_u_x2992_ 1
     x227 c_u_x2993_ 1
     x227 c_u_x2995_ 1
     x228 c_e_x2465_ -1
     x228 c_u_x2596_ -1
     x228 c_u_x2988_ 1
     x228 c_u_x2993_ 1
     x229 c_e_x2465_ -1
     x229 c_u_x2597_ -1
     x229 c_u_x2979_ 1
     x230 c_e_x2465_ -1
     x230 c_u_x2598_ -1
     x230 c_u_x2980_ 1
     x230 c_u_x2984_ 1
     x230 c_u_x2989_ 1
     x231 c_e_x2465_ -1
     x231 c_u_x2617_ -1
     x231 c_u_x2981_ 1
     x231 c_u_x2987_ 1
     x231 c_u_x2988_ 1
     x231 c_u_x2993_ 1
     x232 c_e_x2465_ -1
     x232 c_u_x2618_ -1
     x232 c_u_x2982_ 1
     x232 c_u_x2984_ 1
     x232 c_u_x2988_ 1
     x233 c_e_x2467_ -1
     x233 c_u_x2574_ -1
     x233 c_u_x2984_ 1
     x233 c_u_x2997_ 1
     x233 c_u_x2998_ 1
     x233 c_u_x2999_ 1
     x233 c_u_x3001_ 1
     x233 c_u_x3002_ 1
     x233 c_u_x3003_ 1
     x233 c_u_x3004_ 1
     x233 c_u_x3005_ 1
     x233 c_u_x3018_ 1
     x234 c_e_x2467_ -1
     x234 c_u_x2575_ -1
     x234 c_u_x2985_ 1
     x234 c_u_x2998_ 1
     x234 c_u_x2999_ 1
     x234 c_u_x3002_ 1
     x234 c_u_x3003_ 1
     x234 c_u_x3005_ 1
     x235 c_e_x2467_ -1
     x235 c_u_x2576_ -1
     x235 c_u_x2986_ 1
     x235 c_u_x2999_ 1
     x235 c_u_x3003_ 1
     x236 c_e_x2467_ -1
     x236 c_u_x2577_ -1
     x236 c_u_x2987_ 1
     x237 c_e_x2467_ -1
     x237 c_u_x2579_ -1
     x237 c_u_x2988_ 1
     x237 c_u_x2996_ 1
     x237 c_u_x3000_ 1
     x237 c_u_x3004_ 1
     x238 c_e_x2467_ -1
     x238 c_u_x2595_ -1
     x238 c_u_x2989_ 1
     x238 c_u_x2997_ 1
     x238 c_u_x2998_ 1
     x238 c_u_x2999_ 1
     x238 c_u_x3001_ 1
     x238 c_u_x3002_ 1
     x238 c_u_x3003_ 1
     x238 c_u_x3005_ 1
     x238 c_u_x3018_ 1
     x239 c_e_x2467_ -1
     x239 c_u_x2596_ -1
     x239 c_u_x2990_ 1
     x239 c_u_x2998_ 1
     x239 c_u_x2999_ 1
     x239 c_u_x3002_ 1
     x239 c_u_x3003_ 1
     x240 c_e_x2467_ -1
     x240 c_u_x2597_ -1
     x240 c_u_x2991_ 1
     x240 c_u_x2999_ 1
     x240 c_u_x3003_ 1
     x241 c_e_x2467_ -1
     x241 c_u_x2598_ -1
     x241 c_u_x2992_ 1
     x242 c_e_x2467_ -1
     x242 c_u_x2600_ -1
     x242 c_u_x2993_ 1
     x242 c_u_x2996_ 1
     x242 c_u_x3000_ 1
     x243 c_e_x2467_ -1
     x243 c_u_x2618_ -1
     x243 c_u_x2994_ 1
     x243 c_u_x2998_ 1
     x243 c_u_x2999_ 1
     x243 c_u_x3003_ 1
     x244 c_e_x2467_ -1
     x244 c_u_x2619_ -1
     x244 c_u_x2995_ 1
     x244 c_u_x2996_ 1
     x244 c_u_x2999_ 1
     x245 c_e_x2469_ -1
     x245 c_u_x2575_ -1
     x245 c_u_x2996_ 1
     x245 c_u_x3010_ 1
     x245 c_u_x3011_ 1
     x245 c_u_x3012_ 1
     x245 c_u_x3014_ 1
     x245 c_u_x3015_ 1
     x245 c_u_x3016_ 1
     x245 c_u_x3017_ 1
     x246 c_e_x2469_ -1
     x246 c_u_x2576_ -1
     x246 c_u_x3011_ 1
     x246 c_u_x3012_ 1
     x246 c_u_x3015_ 1
     x246 c_u_x3017_ 1
     x247 c_e_x2469_ -1
     x247 c_u_x2577_ -1
     x247 c_u_x2997_ 1
     x247 c_u_x3012_ 1
     x248 c_e_x2469_ -1
     x248 c_u_x2579_ -1
     x248 c_u_x2998_ 1
     x248 c_u_x3008_ 1
     x249 c_e_x2469_ -1
     x249 c_u_x2581_ -1
     x249 c_u_x2999_ 1
     x249 c_u_x3006_ 1
     x249 c_u_x3008_ 1
     x249 c_u_x3009_ 1
     x249 c_u_x3013_ 1
     x249 c_u_x3016_ 1
     x250 c_e_x2469_ -1
     x250 c_u_x2596_ -1
     x250 c_u_x3000_ 1
     x250 c_u_x3010_ 1
     x250 c_u_x3011_ 1
     x250 c_u_x3012_ 1
     x250 c_u_x3014_ 1
     x250 c_u_x3015_ 1
     x250 c_u_x3017_ 1
     x251 c_e_x2469_ -1
     x251 c_u_x2597_ -1
     x251 c_u_x3011_ 1
     x251 c_u_x3012_ 1
     x251 c_u_x3015_ 1
     x252 c_e_x2469_ -1
     x252 c_u_x2598_ -1
     x252 c_u_x3001_ 1
     x252 c_u_x3012_ 1
     x253 c_e_x2469_ -1
     x253 c_u_x2600_ -1
     x253 c_u_x3002_ 1
     x253 c_u_x3008_ 1
     x254 c_e_x2469_ -1
     x254 c_u_x2602_ -1
     x254 c_u_x3003_ 1
     x254 c_u_x3007_ 1
     x254 c_u_x3008_ 1
     x254 c_u_x3009_ 1
     x254 c_u_x3013_ 1
     x255 c_e_x2469_ -1
     x255 c_u_x2618_ -1
     x255 c_u_x3004_ 1
     x255 c_u_x3010_ 1
     x255 c_u_x3011_ 1
     x255 c_u_x3012_ 1
     x255 c_u_x3015_ 1
     x256 c_e_x2469_ -1
     x256 c_u_x2619_ -1
     x256 c_u_x3005_ 1
     x256 c_u_x3008_ 1
     x256 c_u_x3011_ 1
     x256 c_u_x3012_ 1
     x257 c_e_x2471_ -1
     x257 c_u_x2575_ -1
     x257 c_u_x3008_ 1
     x257 c_u_x3021_ 1
     x257 c_u_x3022_ 1
     x257 c_u_x3023_ 1
     x257 c_u_x3025_ 1
     x257 c_u_x3026_ 1
     x257 c_u_x3027_ 1
     x257 c_u_x3028_ 1
     x257 c_u_x3029_ 1
     x258 c_e_x2471_ -1
     x258 c_u_x2576_ -1
     x258 c_u_x3009_ 1
     x258 c_u_x3022_ 1
     x258 c_u_x3023_ 1
     x258 c_u_x3026_ 1
     x258 c_u_x3027_ 1
     x258 c_u_x3028_ 1
     x258 c_u_x3029_ 1
     x259 c_e_x2471_ -1
     x259 c_u_x2577_ -1
     x259 c_u_x3023_ 1
     x259 c_u_x3027_ 1
     x259 c_u_x3029_ 1
     x260 c_e_x2471_ -1
     x260 c_u_x2579_ -1
     x260 c_u_x3010_ 1
     x261 c_e_x2471_ -1
     x261 c_u_x2581_ -1
     x261 c_u_x3011_ 1
     x261 c_u_x3019_ 1
     x262 c_e_x2471_ -1
     x262 c_u_x2583_ -1
     x262 c_u_x3012_ 1
     x262 c_u_x3018_ 1
     x262 c_u_x3019_ 1
     x262 c_u_x3020_ 1
     x262 c_u_x3024_ 1
     x262 c_u_x3028_ 1
     x263 c_e_x2471_ -1
     x263 c_u_x2597_ -1
     x263 c_u_x3013_ 1
     x263 c_u_x3022_ 1
     x263 c_u_x3023_ 1
     x263 c_u_x3026_ 1
     x263 c_u_x3027_ 1
     x263 c_u_x3029_ 1
     x264 c_e_x2471_ -1
     x264 c_u_x2598_ -1
     x264 c_u_x3023_ 1
     x264 c_u_x3027_ 1
     x265 c_e_x2471_ -1
     x265 c_u_x2600_ -1
     x265 c_u_x3014_ 1
     x266 c_e_x2471_ -1
     x266 c_u_x2602_ -1
     x266 c_u_x3015_ 1
     x266 c_u_x3019_ 1
     x267 c_e_x2471_ -1
     x267 c_u_x2619_ -1
     x267 c_u_x3016_ 1
     x267 c_u_x3022_ 1
     x267 c_u_x3023_ 1
     x267 c_u_x3027_ 1
     x268 c_e_x2471_ -1
     x268 c_u_x2621_ -1
     x268 c_u_x3017_ 1
     x268 c_u_x3019_ 1
     x268 c_u_x3023_ 1
     x269 c_e_x2473_ -1
     x269 c_u_x2576_ -1
     x269 c_u_x3019_ 1
     x269 c_u_x3031_ 1
     x269 c_u_x3032_ 1
     x269 c_u_x3034_ 1
     x269 c_u_x3035_ 1
     x269 c_u_x3036_ 1
     x269 c_u_x3037_ 1
     x270 c_e_x2473_ -1
     x270 c_u_x2577_ -1
     x270 c_u_x3020_ 1
     x270 c_u_x3032_ 1
     x270 c_u_x3035_ 1
     x270 c_u_x3037_ 1
     x271 c_e_x2473_ -1
     x271 c_u_x2579_ -1
     x271 c_u_x3021_ 1
     x272 c_e_x2473_ -1
     x272 c_u_x2581_ -1
     x272 c_u_x3022_ 1
     x273 c_e_x2473_ -1
     x273 c_u_x2583_ -1
     x273 c_u_x3023_ 1
     x273 c_u_x3030_ 1
     x273 c_u_x3033_ 1
     x273 c_u_x3036_ 1
     x274 c_e_x2473_ -1
     x274 c_u_x2598_ -1
     x274 c_u_x3024_ 1
     x274 c_u_x3032_ 1
     x274 c_u_x3035_ 1
     x275 c_e_x2473_ -1
     x275 c_u_x2600_ -1
     x275 c_u_x3025_ 1
     x276 c_e_x2473_ -1
     x276 c_u_x2602_ -1
     x276 c_u_x3026_ 1
     x277 c_e_x2473_ -1
     x277 c_u_x2604_ -1
     x277 c_u_x3027_ 1
     x277 c_u_x3030_ 1
     x277 c_u_x3033_ 1
     x278 c_e_x2473_ -1
     x278 c_u_x2621_ -1
     x278 c_u_x3028_ 1
     x278 c_u_x3032_ 1
     x279 c_e_x2473_ -1
     x279 c_u_x2623_ -1
     x279 c_u_x3029_ 1
     x279 c_u_x3030_ 1
     x280 c_e_x2475_ -1
     x280 c_u_x2577_ -1
     x280 c_u_x3030_ 1
     x280 c_u_x3039_ 1
     x280 c_u_x3040_ 1
     x280 c_u_x3041_ 1
     x280 c_u_x3042_ 1
     x281 c_e_x2475_ -1
     x281 c_u_x2579_ -1
     x281 c_u_x3042_ 1
     x282 c_e_x2475_ -1
     x282 c_u_x2581_ -1
     x282 c_u_x3031_ 1
     x283 c_e_x2475_ -1
     x283 c_u_x2583_ -1
     x283 c_u_x3032_ 1
     x283 c_u_x3038_ 1
     x284 c_e_x2475_ -1
     x284 c_u_x2598_ -1
     x284 c_u_x3033_ 1
     x284 c_u_x3039_ 1
     x284 c_u_x3040_ 1
     x284 c_u_x3042_ 1
     x285 c_e_x2475_ -1
     x285 c_u_x2600_ -1
     x286 c_e_x2475_ -1
     x286 c_u_x2602_ -1
     x286 c_u_x3034_ 1
     x287 c_e_x2475_ -1
     x287 c_u_x2604_ -1
     x287 c_u_x3035_ 1
     x287 c_u_x3038_ 1
     x288 c_e_x2475_ -1
     x288 c_u_x2621_ -1
     x288 c_u_x3036_ 1
     x288 c_u_x3039_ 1
     x289 c_e_x2475_ -1
     x289 c_u_x2623_ -1
     x289 c_u_x3037_ 1
     x289 c_u_x3038_ 1
     x290 c_e_x2477_ -1
     x290 c_u_x2577_ -1
     x290 c_u_x3038_ 1
     x291 c_e_x2477_ -1
     x291 c_u_x2579_ -1
     x292 c_e_x2477_ -1
     x292 c_u_x2581_ -1
     x293 c_e_x2477_ -1
     x293 c_u_x2583_ -1
     x293 c_u_x3039_ 1
     x294 c_e_x2477_ -1
     x294 c_u_x2600_ -1
     x295 c_e_x2477_ -1
     x295 c_u_x2602_ -1
     x296 c_e_x2477_ -1
     x296 c_u_x2604_ -1
     x296 c_u_x3040_ 1
     x297 c_e_x2477_ -1
     x297 c_u_x2623_ -1
     x297 c_u_x3041_ 1
     x298 x2434 0.00075175534873930653
     x298 c_e_x2477_ -1
     x298 c_u_x3042_ 1
     x299 c_e_x2479_ -1
     x299 c_u_x2572_ -1
     x299 c_u_x3043_ 1
     x300 c_e_x2479_ -1
     x300 c_u_x2573_ -1
     x300 c_u_x3044_ 1
     x301 c_e_x2479_ -1
     x301 c_u_x2574_ -1
     x302 c_e_x2479_ -1
     x302 c_u_x2575_ -1
     x302 c_u_x3045_ 1
     x303 c_e_x2479_ -1
     x303 c_u_x2576_ -1
     x303 c_u_x3046_ 1
     x304 c_e_x2479_ -1
     x304 c_u_x2593_ -1
     x304 c_u_x3047_ 1
     x305 c_e_x2479_ -1
     x305 c_u_x2594_ -1
     x305 c_u_x3048_ 1
     x306 c_e_x2479_ -1
     x306 c_u_x2595_ -1
     x307 c_e_x2479_ -1
     x307 c_u_x2596_ -1
     x307 c_u_x3049_ 1
     x308 c_e_x2479_ -1
     x308 c_u_x2597_ -1
     x308 c_u_x3050_ 1
     x309 c_e_x2479_ -1
     x309 c_u_x2615_ -1
     x309 c_u_x3051_ 1
     x310 c_e_x2479_ -1
     x310 c_u_x2616_ -1
     x310 c_u_x3052_ 1
     x311 c_e_x2479_ -1
     x311 c_u_x2617_ -1
     x311 c_u_x3053_ 1
     x312 c_e_x2479_ -1
     x312 c_u_x2618_ -1
     x312 c_u_x3054_ 1
     x313 c_e_x2481_ -1
     x313 c_u_x2567_ -1
     x313 c_u_x3055_ 1
     x313 c_u_x3070_ 1
     x313 c_u_x3071_ 1
     x313 c_u_x3075_ 1
     x313 c_u_x3076_ 1
     x313 c_u_x3079_ 1
     x313 c_u_x3080_ 1
     x313 c_u_x3081_ 1
     x313 c_u_x3082_ 1
     x313 c_u_x3083_ 1
     x313 c_u_x3084_ 1
     x313 c_u_x3186_ 1
     x313 c_u_x3187_ 1
     x313 c_u_x3190_ 1
     x313 c_u_x3191_ 1
     x313 c_u_x3194_ 1
     x313 c_u_x3195_ 1
     x313 c_u_x3196_ 1
     x313 c_u_x3197_ 1
     x313 c_u_x3198_ 1
     x313 c_u_x3199_ 1
     x314 c_e_x2481_ -1
     x314 c_u_x2568_ -1
     x314 c_u_x3056_ 1
     x314 c_u_x3071_ 1
     x314 c_u_x3076_ 1
     x314 c_u_x3080_ 1
     x314 c_u_x3081_ 1
     x314 c_u_x3082_ 1
     x314 c_u_x3083_ 1
     x314 c_u_x3084_ 1
     x314 c_u_x3187_ 1
     x314 c_u_x3191_ 1
     x314 c_u_x3195_ 1
     x314 c_u_x3196_ 1
     x314 c_u_x3197_ 1
     x314 c_u_x3198_ 1
     x314 c_u_x3199_ 1
     x315 c_e_x2481_ -1
     x315 c_u_x2569_ -1
     x315 c_u_x3072_ 1
     x315 c_u_x3077_ 1
     x315 c_u_x3081_ 1
     x315 c_u_x3082_ 1
     x315 c_u_x3083_ 1
     x315 c_u_x3084_ 1
     x315 c_u_x3192_ 1
     x315 c_u_x3196_ 1
     x315 c_u_x3197_ 1
     x315 c_u_x3198_ 1
     x315 c_u_x3199_ 1
     x316 c_e_x2481_ -1
     x316 c_u_x2570_ -1
     x316 c_u_x3057_ 1
     x316 c_u_x3067_ 1
     x316 c_u_x3072_ 1
     x316 c_u_x3073_ 1
     x316 c_u_x3077_ 1
     x316 c_u_x3078_ 1
     x316 c_u_x3082_ 1
     x316 c_u_x3083_ 1
     x316 c_u_x3084_ 1
     x316 c_u_x3183_ 1
     x316 c_u_x3188_ 1
     x316 c_u_x3192_ 1
     x316 c_u_x3193_ 1
     x316 c_u_x3197_ 1
     x316 c_u_x3198_ 1
     x316 c_u_x3199_ 1
     x317 c_e_x2481_ -1
     x317 c_u_x2571_ -1
     x317 c_u_x3058_ 1
     x317 c_u_x3067_ 1
     x317 c_u_x3068_ 1
     x317 c_u_x3072_ 1
     x317 c_u_x3073_ 1
     x317 c_u_x3074_ 1
     x317 c_u_x3077_ 1
     x317 c_u_x3078_ 1
     x317 c_u_x3079_ 1
     x317 c_u_x3082_ 1
     x317 c_u_x3083_ 1
     x317 c_u_x3084_ 1
     x317 c_u_x3183_ 1
     x317 c_u_x3184_ 1
     x317 c_u_x3188_ 1
     x317 c_u_x3189_ 1
     x317 c_u_x3192_ 1
     x317 c_u_x3193_ 1
     x317 c_u_x3194_ 1
     x317 c_u_x3197_ 1
     x317 c_u_x3198_ 1
     x317 c_u_x3199_ 1
     x318 c_e_x2481_ -1
     x318 c_u_x2588_ -1
     x318 c_u_x3059_ 1
     x318 c_u_x3070_ 1
     x318 c_u_x3071_ 1
     x318 c_u_x3075_ 1
     x318 c_u_x3076_ 1
     x318 c_u_x3080_ 1
     x318 c_u_x3081_ 1
     x318 c_u_x3083_ 1
     x318 c_u_x3084_ 1
     x318 c_u_x3186_ 1
     x318 c_u_x3187_ 1
     x318 c_u_x3190_ 1
     x318 c_u_x3191_ 1
     x318 c_u_x3195_ 1
     x318 c_u_x3196_ 1
     x318 c_u_x3198_ 1
     x318 c_u_x3199_ 1
     x319 c_e_x2481_ -1
     x319 c_u_x2589_ -1
     x319 c_u_x3060_ 1
     x319 c_u_x3071_ 1
     x319 c_u_x3076_ 1
     x319 c_u_x3081_ 1
     x319 c_u_x3084_ 1
     x319 c_u_x3187_ 1
     x319 c_u_x3191_ 1
     x319 c_u_x3196_ 1
     x319 c_u_x3199_ 1
     x320 c_e_x2481_ -1
     x320 c_u_x2590_ -1
     x320 c_u_x3072_ 1
     x321 c_e_x2481_ -1
     x321 c_u_x2591_ -1
     x321 c_u_x3061_ 1
     x321 c_u_x3067_ 1
     x321 c_u_x3072_ 1
     x321 c_u_x3073_ 1
     x321 c_u_x3077_ 1
     x321 c_u_x3082_ 1
     x321 c_u_x3183_ 1
     x321 c_u_x3188_ 1
     x321 c_u_x3192_ 1
     x321 c_u_x3197_ 1
     x322 c_e_x2481_ -1
     x322 c_u_x2592_ -1
     x322 c_u_x3062_ 1
     x322 c_u_x3067_ 1
     x322 c_u_x3068_ 1
     x322 c_u_x3072_ 1
     x322 c_u_x3073_ 1
     x322 c_u_x3074_ 1
     x322 c_u_x3077_ 1
     x322 c_u_x3078_ 1
     x322 c_u_x3082_ 1
     x322 c_u_x3083_ 1
     x322 c_u_x3183_ 1
     x322 c_u_x3184_ 1
     x322 c_u_x3188_ 1
     x322 c_u_x3189_ 1
     x322 c_u_x3192_ 1
     x322 c_u_x3193_ 1
     x322 c_u_x3197_ 1
     x322 c_u_x3198_ 1
     x323 c_e_x2481_ -1
     x323 c_u_x2609_ -1
     x323 c_u_x3063_ 1
     x323 c_u_x3069_ 1
     x323 c_u_x3070_ 1
     x323 c_u_x3071_ 1
     x323 c_u_x3075_ 1
     x323 c_u_x3076_ 1
     x323 c_u_x3080_ 1
     x323 c_u_x3081_ 1
     x323 c_u_x3084_ 1
     x323 c_u_x3185_ 1
     x323 c_u_x3186_ 1
     x323 c_u_x3187_ 1
     x323 c_u_x3190_ 1
     x323 c_u_x3191_ 1
     x323 c_u_x3195_ 1
     x323 c_u_x3196_ 1
     x323 c_u_x3199_ 1
     x324 c_e_x2481_ -1
     x324 c_u_x2610_ -1
     x324 c_u_x3064_ 1
     x324 c_u_x3070_ 1
     x324 c_u_x3071_ 1
     x324 c_u_x3076_ 1
     x324 c_u_x3081_ 1
     x324 c_u_x3186_ 1
     x324 c_u_x3187_ 1
     x324 c_u_x3191_ 1
     x324 c_u_x3196_ 1
     x325 c_e_x2481_ -1
     x325 c_u_x2611_ -1
     x325 c_u_x3065_ 1
     x325 c_u_x3067_ 1
     x325 c_u_x3071_ 1
     x325 c_u_x3072_ 1
     x325 c_u_x3183_ 1
     x325 c_u_x3187_ 1
     x326 c_e_x2481_ -1
     x326 c_u_x2612_ -1
     x326 c_u_x3066_ 1
     x326 c_u_x3067_ 1
     x326 c_u_x3068_ 1
     x326 c_u_x3072_ 1
     x326 c_u_x3073_ 1
     x326 c_u_x3077_ 1
     x326 c_u_x3183_ 1
     x326 c_u_x3184_ 1
     x326 c_u_x3188_ 1
     x326 c_u_x3192_ 1
     x327 c_e_x2483_ -1
     x327 c_u_x2567_ -1
     x327 c_u_x3067_ 1
     x327 c_u_x3089_ 1
     x327 c_u_x3094_ 1
     x327 c_u_x3098_ 1
     x327 c_u_x3099_ 1
     x327 c_u_x3100_ 1
     x327 c_u_x3101_ 1
     x327 c_u_x3102_ 1
     x327 c_u_x3103_ 1
     x328 c_e_x2483_ -1
     x328 c_u_x2568_ -1
     x328 c_u_x3068_ 1
     x328 c_u_x3095_ 1
     x328 c_u_x3099_ 1
     x328 c_u_x3100_ 1
     x328 c_u_x3101_ 1
     x328 c_u_x3102_ 1
     x328 c_u_x3103_ 1
     x329 c_e_x2483_ -1
     x329 c_u_x2569_ -1
     x329 c_u_x3069_ 1
     x329 c_u_x3085_ 1
     x329 c_u_x3090_ 1
     x329 c_u_x3095_ 1
     x329 c_u_x3096_ 1
     x329 c_u_x3100_ 1
     x329 c_u_x3101_ 1
     x329 c_u_x3102_ 1
     x329 c_u_x3103_ 1
     x330 c_e_x2483_ -1
     x330 c_u_x2570_ -1
     x330 c_u_x3070_ 1
     x330 c_u_x3085_ 1
     x330 c_u_x3086_ 1
     x330 c_u_x3090_ 1
     x330 c_u_x3091_ 1
     x330 c_u_x3095_ 1
     x330 c_u_x3096_ 1
     x330 c_u_x3097_ 1
     x330 c_u_x3100_ 1
     x330 c_u_x3101_ 1
     x330 c_u_x3102_ 1
     x330 c_u_x3103_ 1
     x331 c_e_x2483_ -1
     x331 c_u_x2571_ -1
     x331 c_u_x3071_ 1
     x331 c_u_x3085_ 1
     x331 c_u_x3086_ 1
     x331 c_u_x3087_ 1
     x331 c_u_x3090_ 1
     x331 c_u_x3091_ 1
     x331 c_u_x3092_ 1
     x331 c_u_x3095_ 1
     x331 c_u_x3096_ 1
     x331 c_u_x3097_ 1
     x331 c_u_x3098_ 1
     x331 c_u_x3100_ 1
     x331 c_u_x3101_ 1
     x331 c_u_x3102_ 1
     x331 c_u_x3103_ 1
     x331 c_u_x3126_ 1
     x331 c_u_x3127_ 1
     x331 c_u_x3128_ 1
     x331 c_u_x3129_ 1
     x332 c_e_x2483_ -1
     x332 c_u_x2587_ -1
     x332 c_u_x3072_ 1
     x332 c_u_x3088_ 1
     x332 c_u_x3089_ 1
     x332 c_u_x3093_ 1
     x332 c_u_x3094_ 1
     x332 c_u_x3098_ 1
     x332 c_u_x3099_ 1
     x332 c_u_x3101_ 1
     x332 c_u_x3102_ 1
     x332 c_u_x3103_ 1
     x333 c_e_x2483_ -1
     x333 c_u_x2588_ -1
     x333 c_u_x3073_ 1
     x333 c_u_x3089_ 1
     x333 c_u_x3094_ 1
     x333 c_u_x3099_ 1
     x333 c_u_x3102_ 1
     x333 c_u_x3103_ 1
     x334 c_e_x2483_ -1
     x334 c_u_x2589_ -1
     x334 c_u_x3074_ 1
     x334 c_u_x3103_ 1
     x335 c_e_x2483_ -1
     x335 c_u_x2590_ -1
     x335 c_u_x3085_ 1
     x335 c_u_x3090_ 1
     x335 c_u_x3095_ 1
     x335 c_u_x3100_ 1
     x336 c_e_x2483_ -1
     x336 c_u_x2591_ -1
     x336 c_u_x3075_ 1
     x336 c_u_x3085_ 1
     x336 c_u_x3086_ 1
     x336 c_u_x3090_ 1
     x336 c_u_x3091_ 1
     x336 c_u_x3095_ 1
     x336 c_u_x3096_ 1
     x336 c_u_x3100_ 1
     x336 c_u_x3101_ 1
     x337 c_e_x2483_ -1
     x337 c_u_x2592_ -1
     x337 c_u_x3076_ 1
     x337 c_u_x3085_ 1
     x337 c_u_x3086_ 1
     x337 c_u_x3087_ 1
     x337 c_u_x3090_ 1
     x337 c_u_x3091_ 1
     x337 c_u_x3092_ 1
     x337 c_u_x3095_ 1
     x337 c_u_x3096_ 1
     x337 c_u_x3097_ 1
     x337 c_u_x3100_ 1
     x337 c_u_x3101_ 1
     x337 c_u_x3102_ 1
     x337 c_u_x3126_ 1
     x337 c_u_x3127_ 1
     x338 c_e_x2483_ -1
     x338 c_u_x2609_ -1
     x338 c_u_x3077_ 1
     x338 c_u_x3088_ 1
     x338 c_u_x3089_ 1
     x338 c_u_x3094_ 1
     x338 c_u_x3099_ 1
     x338 c_u_x3103_ 1
     x339 c_e_x2483_ -1
     x339 c_u_x2610_ -1
     x339 c_u_x3078_ 1
     x339 c_u_x3085_ 1
     x339 c_u_x3089_ 1
     x340 c_e_x2483_ -1
     x340 c_u_x2611_ -1
     x340 c_u_x3079_ 1
     x340 c_u_x3085_ 1
     x340 c_u_x3086_ 1
     x340 c_u_x3090_ 1
     x340 c_u_x3095_ 1
     x341 c_e_x2483_ -1
     x341 c_u_x2612_ -1
     x341 c_u_x3080_ 1
     x341 c_u_x3085_ 1
     x341 c_u_x3086_ 1
     x341 c_u_x3087_ 1
     x341 c_u_x3090_ 1
     x341 c_u_x3091_ 1
     x341 c_u_x3095_ 1
     x341 c_u_x3096_ 1
     x341 c_u_x3100_ 1
     x342 c_e_x2483_ -1
     x342 c_u_x2613_ -1
     x342 c_u_x2770_ -1
     x342 c_u_x3081_ 1
     x342 c_u_x3085_ 1
     x342 c_u_x3086_ 1
     x342 c_u_x3087_ 1
     x342 c_u_x3088_ 1
     x342 c_u_x3090_ 1
     x342 c_u_x3091_ 1
     x342 c_u_x3092_ 1
     x342 c_u_x3095_ 1
     x342 c_u_x3096_ 1
     x342 c_u_x3097_ 1
     x342 c_u_x3100_ 1
     x342 c_u_x3101_ 1
     x342 c_u_x3126_ 1
     x342 c_u_x3127_ 1
     x343 c_e_x2483_ -1
     x343 c_u_x2633_ -1
     x343 c_u_x3082_ 1
     x343 c_u_x3085_ 1
     x343 c_u_x3086_ 1
     x343 c_u_x3087_ 1
     x343 c_u_x3088_ 1
     x343 c_u_x3089_ 1
     x343 c_u_x3090_ 1
     x343 c_u_x3094_ 1
     x344 c_e_x2483_ -1
     x344 c_u_x2634_ -1
     x344 c_u_x3083_ 1
     x344 c_u_x3085_ 1
     x344 c_u_x3086_ 1
     x344 c_u_x3087_ 1
     x344 c_u_x3088_ 1
     x344 c_u_x3089_ 1
     x344 c_u_x3090_ 1
     x344 c_u_x3091_ 1
     x344 c_u_x3095_ 1
     x345 c_e_x2483_ -1
     x345 c_u_x2635_ -1
     x345 c_u_x3084_ 1
     x345 c_u_x3085_ 1
     x345 c_u_x3086_ 1
     x345 c_u_x3087_ 1
     x345 c_u_x3088_ 1
     x345 c_u_x3089_ 1
     x345 c_u_x3090_ 1
     x345 c_u_x3091_ 1
     x345 c_u_x3092_ 1
     x345 c_u_x3095_ 1
     x345 c_u_x3096_ 1
     x345 c_u_x3100_ 1
     x346 c_e_x2485_ -1
     x346 c_u_x2566_ -1
     x346 c_u_x3085_ 1
     x346 c_u_x3107_ 1
     x346 c_u_x3112_ 1
     x346 c_u_x3113_ 1
     x346 c_u_x3117_ 1
     x346 c_u_x3118_ 1
     x346 c_u_x3119_ 1
     x346 c_u_x3120_ 1
     x346 c_u_x3121_ 1
     x346 c_u_x3122_ 1
     x346 c_u_x3123_ 1
     x346 c_u_x3124_ 1
     x346 c_u_x3125_ 1
     x347 c_e_x2485_ -1
     x347 c_u_x2567_ -1
     x347 c_u_x3086_ 1
     x347 c_u_x3113_ 1
     x347 c_u_x3114_ 1
     x347 c_u_x3118_ 1
     x347 c_u_x3119_ 1
     x347 c_u_x3120_ 1
     x347 c_u_x3121_ 1
     x347 c_u_x3122_ 1
     x347 c_u_x3123_ 1
     x347 c_u_x3124_ 1
     x347 c_u_x3125_ 1
     x348 c_e_x2485_ -1
     x348 c_u_x2568_ -1
     x348 c_u_x3087_ 1
     x348 c_u_x3108_ 1
     x348 c_u_x3114_ 1
     x348 c_u_x3115_ 1
     x348 c_u_x3119_ 1
     x348 c_u_x3120_ 1
     x348 c_u_x3121_ 1
     x348 c_u_x3122_ 1
     x348 c_u_x3123_ 1
     x348 c_u_x3124_ 1
     x348 c_u_x3125_ 1
     x349 c_e_x2485_ -1
     x349 c_u_x2569_ -1
     x349 c_u_x3088_ 1
     x349 c_u_x3104_ 1
     x349 c_u_x3108_ 1
     x349 c_u_x3109_ 1
     x349 c_u_x3114_ 1
     x349 c_u_x3115_ 1
     x349 c_u_x3116_ 1
     x349 c_u_x3120_ 1
     x349 c_u_x3121_ 1
     x349 c_u_x3122_ 1
     x349 c_u_x3123_ 1
     x349 c_u_x3124_ 1
     x349 c_u_x3125_ 1
     x350 c_e_x2485_ -1
     x350 c_u_x2570_ -1
     x350 c_u_x3089_ 1
     x350 c_u_x3104_ 1
     x350 c_u_x3105_ 1
     x350 c_u_x3108_ 1
     x350 c_u_x3109_ 1
     x350 c_u_x3110_ 1
     x350 c_u_x3114_ 1
     x350 c_u_x3115_ 1
     x350 c_u_x3116_ 1
     x350 c_u_x3117_ 1
     x350 c_u_x3120_ 1
     x350 c_u_x3121_ 1
     x350 c_u_x3122_ 1
     x350 c_u_x3123_ 1
     x350 c_u_x3124_ 1
     x350 c_u_x3125_ 1
     x350 c_u_x3153_ 1
     x350 c_u_x3154_ 1
     x351 c_e_x2485_ -1
     x351 c_u_x2587_ -1
     x351 c_u_x3090_ 1
     x351 c_u_x3107_ 1
     x351 c_u_x3112_ 1
     x351 c_u_x3113_ 1
     x351 c_u_x3118_ 1
     x351 c_u_x3119_ 1
     x351 c_u_x3122_ 1
     x351 c_u_x3123_ 1
     x351 c_u_x3124_ 1
     x351 c_u_x3125_ 1
     x352 c_e_x2485_ -1
     x352 c_u_x2588_ -1
     x352 c_u_x3091_ 1
     x352 c_u_x3113_ 1
     x352 c_u_x3119_ 1
     x352 c_u_x3123_ 1
     x352 c_u_x3124_ 1
     x352 c_u_x3125_ 1
     x353 c_e_x2485_ -1
     x353 c_u_x2589_ -1
     x353 c_u_x3092_ 1
     x353 c_u_x3108_ 1
     x353 c_u_x3114_ 1
     x353 c_u_x3120_ 1
     x353 c_u_x3124_ 1
     x353 c_u_x3125_ 1
     x354 c_e_x2485_ -1
     x354 c_u_x2590_ -1
     x354 c_u_x3093_ 1
     x354 c_u_x3104_ 1
     x354 c_u_x3108_ 1
     x354 c_u_x3109_ 1
     x354 c_u_x3114_ 1
     x354 c_u_x3115_ 1
     x354 c_u_x3120_ 1
     x354 c_u_x3121_ 1
     x354 c_u_x3124_ 1
     x354 c_u_x3125_ 1
     x355 c_e_x2485_ -1
     x355 c_u_x2591_ -1
     x355 c_u_x3094_ 1
     x355 c_u_x3104_ 1
     x355 c_u_x3105_ 1
     x355 c_u_x3108_ 1
     x355 c_u_x3109_ 1
     x355 c_u_x3110_ 1
     x355 c_u_x3114_ 1
     x355 c_u_x3115_ 1
     x355 c_u_x3116_ 1
     x355 c_u_x3120_ 1
     x355 c_u_x3121_ 1
     x355 c_u_x3122_ 1
     x355 c_u_x3124_ 1
     x355 c_u_x3125_ 1
     x356 c_e_x2485_ -1
     x356 c_u_x2608_ -1
     x356 c_u_x3095_ 1
     x356 c_u_x3106_ 1
     x356 c_u_x3107_ 1
     x356 c_u_x3112_ 1
     x356 c_u_x3113_ 1
     x356 c_u_x3118_ 1
     x356 c_u_x3119_ 1
     x356 c_u_x3123_ 1
     x356 c_u_x3125_ 1
     x357 c_e_x2485_ -1
     x357 c_u_x2609_ -1
     x357 c_u_x3096_ 1
     x357 c_u_x3107_ 1
     x357 c_u_x3113_ 1
     x357 c_u_x3119_ 1
     x358 c_e_x2485_ -1
     x358 c_u_x2610_ -1
     x358 c_u_x3097_ 1
     x358 c_u_x3104_ 1
     x358 c_u_x3108_ 1
     x358 c_u_x3114_ 1
     x359 c_e_x2485_ -1
     x359 c_u_x2611_ -1
     x359 c_u_x3098_ 1
     x359 c_u_x3104_ 1
     x359 c_u_x3105_ 1
     x359 c_u_x3108_ 1
     x359 c_u_x3109_ 1
     x359 c_u_x3114_ 1
     x359 c_u_x3115_ 1
     x359 c_u_x3120_ 1
     x359 c_u_x3124_ 1
     x360 c_e_x2485_ -1
     x360 c_u_x2612_ -1
     x360 c_u_x3099_ 1
     x360 c_u_x3104_ 1
     x360 c_u_x3105_ 1
     x360 c_u_x3106_ 1
     x360 c_u_x3108_ 1
     x360 c_u_x3109_ 1
     x360 c_u_x3110_ 1
     x360 c_u_x3114_ 1
     x360 c_u_x3115_ 1
     x360 c_u_x3116_ 1
     x360 c_u_x3120_ 1
     x360 c_u_x3121_ 1
     x360 c_u_x3124_ 1
     x360 c_u_x3125_ 1
     x361 c_e_x2485_ -1
     x361 c_u_x2631_ -1
     x361 c_u_x3100_ 1
     x361 c_u_x3104_ 1
     x361 c_u_x3105_ 1
     x361 c_u_x3106_ 1
     x361 c_u_x3107_ 1
     x361 c_u_x3108_ 1
     x361 c_u_x3112_ 1
     x361 c_u_x3113_ 1
     x361 c_u_x3119_ 1
     x362 c_e_x2485_ -1
     x362 c_u_x2633_ -1
     x362 c_u_x3101_ 1
     x362 c_u_x3104_ 1
     x362 c_u_x3105_ 1
     x362 c_u_x3106_ 1
     x362 c_u_x3107_ 1
     x362 c_u_x3108_ 1
     x362 c_u_x3109_ 1
     x362 c_u_x3113_ 1
     x362 c_u_x3114_ 1
     x363 c_e_x2485_ -1
     x363 c_u_x2634_ -1
     x363 c_u_x3102_ 1
     x363 c_u_x3104_ 1
     x363 c_u_x3105_ 1
     x363 c_u_x3106_ 1
     x363 c_u_x3107_ 1
     x363 c_u_x3108_ 1
     x363 c_u_x3109_ 1
     x363 c_u_x3110_ 1
     x363 c_u_x3114_ 1
     x363 c_u_x3115_ 1
     x363 c_u_x3120_ 1
     x364 c_e_x2485_ -1
     x364 c_u_x2635_ -1
     x364 c_u_x3103_ 1
     x364 c_u_x3104_ 1
     x364 c_u_x3105_ 1
     x364 c_u_x3106_ 1
     x364 c_u_x3107_ 1
     x364 c_u_x3108_ 1
     x364 c_u_x3109_ 1
     x364 c_u_x3110_ 1
     x364 c_u_x3111_ 1
     x364 c_u_x3114_ 1
     x364 c_u_x3115_ 1
     x364 c_u_x3116_ 1
     x364 c_u_x3120_ 1
     x364 c_u_x3121_ 1
     x364 c_u_x3124_ 1
     x364 c_u_x3152_ 1
     x365 c_e_x2487_ -1
     x365 c_u_x2566_ -1
     x365 c_u_x3104_ 1
     x365 c_u_x3138_ 1
     x365 c_u_x3142_ 1
     x365 c_u_x3143_ 1
     x365 c_u_x3144_ 1
     x365 c_u_x3145_ 1
     x365 c_u_x3146_ 1
     x365 c_u_x3147_ 1
     x365 c_u_x3148_ 1
     x365 c_u_x3149_ 1
     x365 c_u_x3150_ 1
     x365 c_u_x3151_ 1
     x366 c_e_x2487_ -1
     x366 c_u_x2567_ -1
     x366 c_u_x3105_ 1
     x366 c_u_x3139_ 1
     x366 c_u_x3143_ 1
     x366 c_u_x3144_ 1
     x366 c_u_x3145_ 1
     x366 c_u_x3146_ 1
     x366 c_u_x3147_ 1
     x366 c_u_x3148_ 1
     x366 c_u_x3149_ 1
     x366 c_u_x3150_ 1
     x366 c_u_x3151_ 1
     x367 c_e_x2487_ -1
     x367 c_u_x2568_ -1
     x367 c_u_x3106_ 1
     x367 c_u_x3130_ 1
     x367 c_u_x3134_ 1
     x367 c_u_x3139_ 1
     x367 c_u_x3140_ 1
     x367 c_u_x3144_ 1
     x367 c_u_x3145_ 1
     x367 c_u_x3146_ 1
     x367 c_u_x3147_ 1
     x367 c_u_x3148_ 1
     x367 c_u_x3149_ 1
     x367 c_u_x3150_ 1
     x367 c_u_x3151_ 1
     x368 c_e_x2487_ -1
     x368 c_u_x2569_ -1
     x368 c_u_x3107_ 1
     x368 c_u_x3130_ 1
     x368 c_u_x3131_ 1
     x368 c_u_x3134_ 1
     x368 c_u_x3135_ 1
     x368 c_u_x3139_ 1
     x368 c_u_x3140_ 1
     x368 c_u_x3141_ 1
     x368 c_u_x3144_ 1
     x368 c_u_x3145_ 1
     x368 c_u_x3146_ 1
     x368 c_u_x3147_ 1
     x368 c_u_x3148_ 1
     x368 c_u_x3149_ 1
     x368 c_u_x3150_ 1
     x368 c_u_x3151_ 1
     x368 c_u_x3181_ 1
     x368 c_u_x3182_ 1
     x369 c_e_x2487_ -1
     x369 c_u_x2586_ -1
     x369 c_u_x3108_ 1
     x369 c_u_x3126_ 1
     x369 c_u_x3133_ 1
     x369 c_u_x3137_ 1
     x369 c_u_x3138_ 1
     x369 c_u_x3142_ 1
     x369 c_u_x3143_ 1
     x369 c_u_x3146_ 1
     x369 c_u_x3147_ 1
     x369 c_u_x3148_ 1
     x369 c_u_x3149_ 1
     x369 c_u_x3150_ 1
     x369 c_u_x3151_ 1
     x370 c_e_x2487_ -1
     x370 c_u_x2587_ -1
     x370 c_u_x3109_ 1
     x370 c_u_x3138_ 1
     x370 c_u_x3143_ 1
     x370 c_u_x3147_ 1
     x370 c_u_x3148_ 1
     x370 c_u_x3149_ 1
     x370 c_u_x3150_ 1
     x370 c_u_x3151_ 1
     x371 c_e_x2487_ -1
     x371 c_u_x2588_ -1
     x371 c_u_x3110_ 1
     x371 c_u_x3144_ 1
     x371 c_u_x3148_ 1
     x371 c_u_x3149_ 1
     x371 c_u_x3150_ 1
     x371 c_u_x3151_ 1
     x372 c_e_x2487_ -1
     x372 c_u_x2589_ -1
     x372 c_u_x3111_ 1
     x372 c_u_x3130_ 1
     x372 c_u_x3134_ 1
     x372 c_u_x3139_ 1
     x372 c_u_x3144_ 1
     x372 c_u_x3145_ 1
     x372 c_u_x3149_ 1
     x372 c_u_x3150_ 1
     x372 c_u_x3151_ 1
     x373 c_e_x2487_ -1
     x373 c_u_x2590_ -1
     x373 c_u_x3112_ 1
     x373 c_u_x3130_ 1
     x373 c_u_x3131_ 1
     x373 c_u_x3134_ 1
     x373 c_u_x3135_ 1
     x373 c_u_x3139_ 1
     x373 c_u_x3140_ 1
     x373 c_u_x3144_ 1
     x373 c_u_x3145_ 1
     x373 c_u_x3146_ 1
     x373 c_u_x3149_ 1
     x373 c_u_x3150_ 1
     x373 c_u_x3151_ 1
     x374 c_e_x2487_ -1
     x374 c_u_x2591_ -1
     x374 c_u_x3113_ 1
     x374 c_u_x3130_ 1
     x374 c_u_x3131_ 1
     x374 c_u_x3132_ 1
     x374 c_u_x3134_ 1
     x374 c_u_x3135_ 1
     x374 c_u_x3136_ 1
     x374 c_u_x3139_ 1
     x374 c_u_x3140_ 1
     x374 c_u_x3141_ 1
     x374 c_u_x3144_ 1
     x374 c_u_x3145_ 1
     x374 c_u_x3146_ 1
     x374 c_u_x3147_ 1
     x374 c_u_x3149_ 1
     x374 c_u_x3150_ 1
     x374 c_u_x3151_ 1
     x374 c_u_x3179_ 1
     x374 c_u_x3180_ 1
     x374 c_u_x3181_ 1
     x374 c_u_x3182_ 1
     x375 c_e_x2487_ -1
     x375 c_u_x2607_ -1
     x375 c_u_x3114_ 1
     x375 c_u_x3127_ 1
     x375 c_u_x3132_ 1
     x375 c_u_x3133_ 1
     x375 c_u_x3137_ 1
     x375 c_u_x3138_ 1
     x375 c_u_x3142_ 1
     x375 c_u_x3143_ 1
     x375 c_u_x3147_ 1
     x375 c_u_x3148_ 1
     x375 c_u_x3150_ 1
     x375 c_u_x3151_ 1
     x376 c_e_x2487_ -1
     x376 c_u_x2608_ -1
     x376 c_u_x3115_ 1
     x376 c_u_x3133_ 1
     x376 c_u_x3138_ 1
     x376 c_u_x3143_ 1
     x376 c_u_x3148_ 1
     x376 c_u_x3151_ 1
     x377 c_e_x2487_ -1
     x377 c_u_x2609_ -1
     x377 c_u_x3116_ 1
     x377 c_u_x3130_ 1
     x378 c_e_x2487_ -1
     x378 c_u_x2610_ -1
     x378 c_u_x3117_ 1
     x378 c_u_x3130_ 1
     x378 c_u_x3131_ 1
     x378 c_u_x3134_ 1
     x378 c_u_x3139_ 1
     x378 c_u_x3144_ 1
     x378 c_u_x3149_ 1
     x379 c_e_x2487_ -1
     x379 c_u_x2611_ -1
     x379 c_u_x3118_ 1
     x379 c_u_x3130_ 1
     x379 c_u_x3131_ 1
     x379 c_u_x3132_ 1
     x379 c_u_x3134_ 1
     x379 c_u_x3135_ 1
     x379 c_u_x3139_ 1
     x379 c_u_x3140_ 1
     x379 c_u_x3144_ 1
     x379 c_u_x3145_ 1
     x379 c_u_x3149_ 1
     x379 c_u_x3150_ 1
     x380 c_e_x2487_ -1
     x380 c_u_x2612_ -1
     x380 c_u_x3119_ 1
     x380 c_u_x3130_ 1
     x380 c_u_x3131_ 1
     x380 c_u_x3132_ 1
     x380 c_u_x3133_ 1
     x380 c_u_x3134_ 1
     x380 c_u_x3135_ 1
     x380 c_u_x3136_ 1
     x380 c_u_x3139_ 1
     x380 c_u_x3140_ 1
     x380 c_u_x3141_ 1
     x380 c_u_x3144_ 1
     x380 c_u_x3145_ 1
     x380 c_u_x3146_ 1
     x380 c_u_x3149_ 1
     x380 c_u_x3150_ 1
     x380 c_u_x3151_ 1
     x380 c_u_x3179_ 1
     x380 c_u_x3180_ 1
     x380 c_u_x3181_ 1
     x381 c_e_x2487_ -1
     x381 c_u_x2629_ -1
     x381 c_u_x3120_ 1
     x381 c_u_x3128_ 1
     x381 c_u_x3130_ 1
     x381 c_u_x3131_ 1
     x381 c_u_x3132_ 1
     x381 c_u_x3133_ 1
     x381 c_u_x3137_ 1
     x381 c_u_x3138_ 1
     x381 c_u_x3143_ 1
     x381 c_u_x3148_ 1
     x382 c_e_x2487_ -1
     x382 c_u_x2631_ -1
     x382 c_u_x3121_ 1
     x382 c_u_x3130_ 1
     x382 c_u_x3131_ 1
     x382 c_u_x3132_ 1
     x382 c_u_x3133_ 1
     x382 c_u_x3134_ 1
     x382 c_u_x3138_ 1
     x383 c_e_x2487_ -1
     x383 c_u_x2633_ -1
     x383 c_u_x3122_ 1
     x383 c_u_x3130_ 1
     x383 c_u_x3131_ 1
     x383 c_u_x3132_ 1
     x383 c_u_x3133_ 1
     x383 c_u_x3134_ 1
     x383 c_u_x3135_ 1
     x383 c_u_x3139_ 1
     x383 c_u_x3144_ 1
     x384 c_e_x2487_ -1
     x384 c_u_x2634_ -1
     x384 c_u_x3123_ 1
     x384 c_u_x3130_ 1
     x384 c_u_x3131_ 1
     x384 c_u_x3132_ 1
     x384 c_u_x3133_ 1
     x384 c_u_x3134_ 1
     x384 c_u_x3135_ 1
     x384 c_u_x3136_ 1
     x384 c_u_x3139_ 1
     x384 c_u_x3140_ 1
     x384 c_u_x3144_ 1
     x384 c_u_x3145_ 1
     x384 c_u_x3149_ 1
     x385 c_e_x2487_ -1
     x385 c_u_x2646_ -1
     x385 c_u_x3124_ 1
     x385 c_u_x3129_ 1
     x385 c_u_x3130_ 1
     x385 c_u_x3131_ 1
     x385 c_u_x3132_ 1
     x385 c_u_x3133_ 1
     x385 c_u_x3134_ 1
     x385 c_u_x3135_ 1
     x385 c_u_x3136_ 1
     x385 c_u_x3137_ 1
     x385 c_u_x3138_ 1
     x385 c_u_x3139_ 1
     x385 c_u_x3143_ 1
     x386 c_e_x2487_ -1
     x386 c_u_x2648_ -1
     x386 c_u_x3125_ 1
     x386 c_u_x3130_ 1
     x386 c_u_x3131_ 1
     x386 c_u_x3132_ 1
     x386 c_u_x3133_ 1
     x386 c_u_x3134_ 1
     x386 c_u_x3135_ 1
     x386 c_u_x3136_ 1
     x386 c_u_x3137_ 1
     x386 c_u_x3138_ 1
     x386 c_u_x3139_ 1
     x386 c_u_x3140_ 1
     x386 c_u_x3144_ 1
     x387 c_e_x2489_ -1
     x387 c_u_x2565_ -1
     x387 c_u_x3130_ 1
     x387 c_u_x3152_ 1
     x387 c_u_x3158_ 1
     x387 c_u_x3163_ 1
     x387 c_u_x3167_ 1
     x387 c_u_x3168_ 1
     x387 c_u_x3169_ 1
     x387 c_u_x3170_ 1
     x387 c_u_x3171_ 1
     x387 c_u_x3172_ 1
     x387 c_u_x3173_ 1
     x387 c_u_x3174_ 1
     x387 c_u_x3175_ 1
     x387 c_u_x3176_ 1
     x387 c_u_x3177_ 1
     x387 c_u_x3178_ 1
     x388 c_e_x2489_ -1
     x388 c_u_x2566_ -1
     x388 c_u_x3131_ 1
     x388 c_u_x3164_ 1
     x388 c_u_x3168_ 1
     x388 c_u_x3169_ 1
     x388 c_u_x3170_ 1
     x388 c_u_x3171_ 1
     x388 c_u_x3172_ 1
     x388 c_u_x3173_ 1
     x388 c_u_x3174_ 1
     x388 c_u_x3175_ 1
     x388 c_u_x3176_ 1
     x388 c_u_x3177_ 1
     x388 c_u_x3178_ 1
     x389 c_e_x2489_ -1
     x389 c_u_x2567_ -1
     x389 c_u_x3132_ 1
     x389 c_u_x3159_ 1
     x389 c_u_x3164_ 1
     x389 c_u_x3165_ 1
     x389 c_u_x3169_ 1
     x389 c_u_x3170_ 1
     x389 c_u_x3171_ 1
     x389 c_u_x3172_ 1
     x389 c_u_x3173_ 1
     x389 c_u_x3174_ 1
     x389 c_u_x3175_ 1
     x389 c_u_x3176_ 1
     x389 c_u_x3177_ 1
     x389 c_u_x3178_ 1
     x390 c_e_x2489_ -1
     x390 c_u_x2568_ -1
     x390 c_u_x3133_ 1
     x390 c_u_x3155_ 1
     x390 c_u_x3159_ 1
     x390 c_u_x3160_ 1
     x390 c_u_x3164_ 1
     x390 c_u_x3165_ 1
     x390 c_u_x3166_ 1
     x390 c_u_x3170_ 1
     x390 c_u_x3171_ 1
     x390 c_u_x3172_ 1
     x390 c_u_x3173_ 1
     x390 c_u_x3174_ 1
     x390 c_u_x3175_ 1
     x390 c_u_x3176_ 1
     x390 c_u_x3177_ 1
     x390 c_u_x3178_ 1
     x391 c_e_x2489_ -1
     x391 c_u_x2586_ -1
     x391 c_u_x3134_ 1
     x391 c_u_x3158_ 1
     x391 c_u_x3163_ 1
     x391 c_u_x3168_ 1
     x391 c_u_x3169_ 1
     x391 c_u_x3173_ 1
     x391 c_u_x3174_ 1
     x391 c_u_x3175_ 1
     x391 c_u_x3176_ 1
     x391 c_u_x3177_ 1
     x391 c_u_x3178_ 1
     x392 c_e_x2489_ -1
     x392 c_u_x2587_ -1
     x392 c_u_x3135_ 1
     x392 c_u_x3169_ 1
     x392 c_u_x3170_ 1
     x392 c_u_x3174_ 1
     x392 c_u_x3175_ 1
     x392 c_u_x3176_ 1
     x392 c_u_x3177_ 1
     x392 c_u_x3178_ 1
     x393 c_e_x2489_ -1
     x393 c_u_x2588_ -1
     x393 c_u_x3136_ 1
     x393 c_u_x3159_ 1
     x393 c_u_x3164_ 1
     x393 c_u_x3170_ 1
     x393 c_u_x3171_ 1
     x393 c_u_x3175_ 1
     x393 c_u_x3176_ 1
     x393 c_u_x3177_ 1
     x393 c_u_x3178_ 1
     x394 c_e_x2489_ -1
     x394 c_u_x2589_ -1
     x394 c_u_x3137_ 1
     x394 c_u_x3155_ 1
     x394 c_u_x3159_ 1
     x394 c_u_x3160_ 1
     x394 c_u_x3164_ 1
     x394 c_u_x3165_ 1
     x394 c_u_x3170_ 1
     x394 c_u_x3171_ 1
     x394 c_u_x3172_ 1
     x394 c_u_x3175_ 1
     x394 c_u_x3176_ 1
     x394 c_u_x3177_ 1
     x394 c_u_x3178_ 1
     x395 c_e_x2489_ -1
     x395 c_u_x2590_ -1
     x395 c_u_x3138_ 1
     x395 c_u_x3155_ 1
     x395 c_u_x3156_ 1
     x395 c_u_x3159_ 1
     x395 c_u_x3160_ 1
     x395 c_u_x3161_ 1
     x395 c_u_x3164_ 1
     x395 c_u_x3165_ 1
     x395 c_u_x3166_ 1
     x395 c_u_x3170_ 1
     x395 c_u_x3171_ 1
     x395 c_u_x3172_ 1
     x395 c_u_x3173_ 1
     x395 c_u_x3175_ 1
     x395 c_u_x3176_ 1
     x395 c_u_x3177_ 1
     x395 c_u_x3178_ 1
     x396 c_e_x2489_ -1
     x396 c_u_x2607_ -1
     x396 c_u_x3139_ 1
     x396 c_u_x3157_ 1
     x396 c_u_x3158_ 1
     x396 c_u_x3163_ 1
     x396 c_u_x3168_ 1
     x396 c_u_x3169_ 1
     x396 c_u_x3174_ 1
     x396 c_u_x3177_ 1
     x396 c_u_x3178_ 1
     x397 c_e_x2489_ -1
     x397 c_u_x2608_ -1
     x397 c_u_x3140_ 1
     x397 c_u_x3158_ 1
     x397 c_u_x3169_ 1
     x397 c_u_x3178_ 1
     x398 c_e_x2489_ -1
     x398 c_u_x2609_ -1
     x398 c_u_x3141_ 1
     x398 c_u_x3155_ 1
     x398 c_u_x3159_ 1
     x398 c_u_x3164_ 1
     x398 c_u_x3170_ 1
     x398 c_u_x3175_ 1
     x399 c_e_x2489_ -1
     x399 c_u_x2610_ -1
     x399 c_u_x3142_ 1
     x399 c_u_x3155_ 1
     x399 c_u_x3156_ 1
     x399 c_u_x3159_ 1
     x399 c_u_x3160_ 1
     x399 c_u_x3164_ 1
     x399 c_u_x3165_ 1
     x399 c_u_x3170_ 1
     x399 c_u_x3171_ 1
     x399 c_u_x3175_ 1
     x399 c_u_x3176_ 1
     x400 c_e_x2489_ -1
     x400 c_u_x2611_ -1
     x400 c_u_x3143_ 1
     x400 c_u_x3155_ 1
     x400 c_u_x3156_ 1
     x400 c_u_x3157_ 1
     x400 c_u_x3159_ 1
     x400 c_u_x3160_ 1
     x400 c_u_x3161_ 1
     x400 c_u_x3164_ 1
     x400 c_u_x3165_ 1
     x400 c_u_x3166_ 1
     x400 c_u_x3170_ 1
     x400 c_u_x3171_ 1
     x400 c_u_x3172_ 1
     x400 c_u_x3175_ 1
     x400 c_u_x3176_ 1
     x400 c_u_x3177_ 1
     x401 c_e_x2489_ -1
     x401 c_u_x2627_ -1
     x401 c_u_x3144_ 1
     x401 c_u_x3153_ 1
     x401 c_u_x3155_ 1
     x401 c_u_x3156_ 1
     x401 c_u_x3157_ 1
     x401 c_u_x3158_ 1
     x401 c_u_x3162_ 1
     x401 c_u_x3163_ 1
     x401 c_u_x3168_ 1
     x401 c_u_x3169_ 1
     x401 c_u_x3174_ 1
     x401 c_u_x3178_ 1
     x402 c_e_x2489_ -1
     x402 c_u_x2629_ -1
     x402 c_u_x3145_ 1
     x402 c_u_x3155_ 1
     x402 c_u_x3156_ 1
     x402 c_u_x3157_ 1
     x402 c_u_x3158_ 1
     x402 c_u_x3159_ 1
     x402 c_u_x3163_ 1
     x402 c_u_x3169_ 1
     x403 c_e_x2489_ -1
     x403 c_u_x2631_ -1
     x403 c_u_x3146_ 1
     x403 c_u_x3155_ 1
     x403 c_u_x3156_ 1
     x403 c_u_x3157_ 1
     x403 c_u_x3158_ 1
     x403 c_u_x3159_ 1
     x403 c_u_x3160_ 1
     x403 c_u_x3164_ 1
     x403 c_u_x3170_ 1
     x404 c_e_x2489_ -1
     x404 c_u_x2633_ -1
     x404 c_u_x3147_ 1
     x404 c_u_x3155_ 1
     x404 c_u_x3156_ 1
     x404 c_u_x3157_ 1
     x404 c_u_x3158_ 1
     x404 c_u_x3159_ 1
     x404 c_u_x3160_ 1
     x404 c_u_x3161_ 1
     x404 c_u_x3164_ 1
     x404 c_u_x3165_ 1
     x404 c_u_x3170_ 1
     x404 c_u_x3171_ 1
     x404 c_u_x3175_ 1
     x405 c_e_x2489_ -1
     x405 c_u_x2634_ -1
     x405 c_u_x3148_ 1
     x405 c_u_x3155_ 1
     x405 c_u_x3156_ 1
     x405 c_u_x3157_ 1
     x405 c_u_x3158_ 1
     x405 c_u_x3159_ 1
     x405 c_u_x3160_ 1
     x405 c_u_x3161_ 1
     x405 c_u_x3162_ 1
     x405 c_u_x3164_ 1
     x405 c_u_x3165_ 1
     x405 c_u_x3166_ 1
     x405 c_u_x3170_ 1
     x405 c_u_x3171_ 1
     x405 c_u_x3172_ 1
     x405 c_u_x3175_ 1
     x405 c_u_x3176_ 1
     x406 c_e_x2489_ -1
     x406 c_u_x2644_ -1
     x406 c_u_x3149_ 1
     x406 c_u_x3154_ 1
     x406 c_u_x3155_ 1
     x406 c_u_x3156_ 1
     x406 c_u_x3157_ 1
     x406 c_u_x3158_ 1
     x406 c_u_x3159_ 1
     x406 c_u_x3160_ 1
     x406 c_u_x3161_ 1
     x406 c_u_x3162_ 1
     x406 c_u_x3163_ 1
     x406 c_u_x3164_ 1
     x406 c_u_x3168_ 1
     x406 c_u_x3169_ 1
     x407 c_e_x2489_ -1
     x407 c_u_x2646_ -1
     x407 c_u_x3150_ 1
     x407 c_u_x3155_ 1
     x407 c_u_x3156_ 1
     x407 c_u_x3157_ 1
     x407 c_u_x3158_ 1
     x407 c_u_x3159_ 1
     x407 c_u_x3160_ 1
     x407 c_u_x3161_ 1
     x407 c_u_x3162_ 1
     x407 c_u_x3163_ 1
     x407 c_u_x3164_ 1
     x407 c_u_x3165_ 1
     x407 c_u_x3169_ 1
     x407 c_u_x3170_ 1
     x408 c_e_x2489_ -1
     x408 c_u_x2648_ -1
     x408 c_u_x3151_ 1
     x408 c_u_x3155_ 1
     x408 c_u_x3156_ 1
     x408 c_u_x3157_ 1
     x408 c_u_x3158_ 1
     x408 c_u_x3159_ 1
     x408 c_u_x3160_ 1
     x408 c_u_x3161_ 1
     x408 c_u_x3162_ 1
     x408 c_u_x3163_ 1
     x408 c_u_x3164_ 1
     x408 c_u_x3165_ 1
     x408 c_u_x3166_ 1
     x408 c_u_x3170_ 1
     x408 c_u_x3171_ 1
     x408 c_u_x3175_ 1
     x409 c_e_x2491_ -1
     x409 c_u_x2565_ -1
     x409 c_u_x3155_ 1
     x410 c_e_x2491_ -1
     x410 c_u_x2566_ -1
     x410 c_u_x3156_ 1
     x411 c_e_x2491_ -1
     x411 c_u_x2567_ -1
     x411 c_u_x3157_ 1
     x412 c_e_x2491_ -1
     x412 c_u_x2568_ -1
     x412 c_u_x3158_ 1
     x413 c_e_x2491_ -1
     x413 c_u_x2585_ -1
     x413 c_u_x3159_ 1
     x413 c_u_x3179_ 1
     x414 c_e_x2491_ -1
     x414 c_u_x2586_ -1
     x414 c_u_x3160_ 1
     x415 c_e_x2491_ -1
     x415 c_u_x2587_ -1
     x415 c_u_x3161_ 1
     x416 c_e_x2491_ -1
     x416 c_u_x2588_ -1
     x416 c_u_x3162_ 1
     x417 c_e_x2491_ -1
     x417 c_u_x2589_ -1
     x417 c_u_x3163_ 1
     x418 c_e_x2491_ -1
     x418 c_u_x2606_ -1
     x418 c_u_x3164_ 1
     x418 c_u_x3180_ 1
     x419 c_e_x2491_ -1
     x419 c_u_x2607_ -1
     x419 c_u_x3165_ 1
     x420 c_e_x2491_ -1
     x420 c_u_x2608_ -1
     x420 c_u_x3166_ 1
     x421 c_e_x2491_ -1
     x421 c_u_x2609_ -1
     x421 c_u_x3167_ 1
     x422 c_e_x2491_ -1
     x422 c_u_x2610_ -1
     x422 c_u_x3168_ 1
     x423 c_e_x2491_ -1
     x423 c_u_x2611_ -1
     x423 c_u_x3169_ 1
     x424 c_e_x2491_ -1
     x424 c_u_x2625_ -1
     x424 c_u_x3170_ 1
     x424 c_u_x3181_ 1
     x425 c_e_x2491_ -1
     x425 c_u_x2627_ -1
     x425 c_u_x3171_ 1
     x426 c_e_x2491_ -1
     x426 c_u_x2629_ -1
     x426 c_u_x3172_ 1
     x427 c_e_x2491_ -1
     x427 c_u_x2631_ -1
     x427 c_u_x3173_ 1
     x428 c_e_x2491_ -1
     x428 c_u_x2633_ -1
     x428 c_u_x3174_ 1
     x429 c_e_x2491_ -1
     x429 c_u_x2642_ -1
     x429 c_u_x3175_ 1
     x429 c_u_x3182_ 1
     x430 c_e_x2491_ -1
     x430 c_u_x2644_ -1
     x430 c_u_x3176_ 1
     x431 c_e_x2491_ -1
     x431 c_u_x2646_ -1
     x431 c_u_x3177_ 1
     x432 c_e_x2491_ -1
     x432 c_u_x2648_ -1
     x432 c_u_x3178_ 1
     x433 c_e_x2493_ -1
     x433 c_u_x2567_ -1
     x433 c_u_x3183_ 1
     x433 c_u_x3202_ 1
     x433 c_u_x3203_ 1
     x433 c_u_x3206_ 1
     x433 c_u_x3207_ 1
     x433 c_u_x3208_ 1
     x433 c_u_x3211_ 1
     x433 c_u_x3212_ 1
     x433 c_u_x3213_ 1
     x433 c_u_x3214_ 1
     x433 c_u_x3215_ 1
     x433 c_u_x3216_ 1
     x433 c_u_x3217_ 1
     x433 c_u_x3218_ 1
     x433 c_u_x3240_ 1
     x434 c_e_x2493_ -1
     x434 c_u_x2568_ -1
     x434 c_u_x3184_ 1
     x434 c_u_x3203_ 1
     x434 c_u_x3207_ 1
     x434 c_u_x3208_ 1
     x434 c_u_x3212_ 1
     x434 c_u_x3213_ 1
     x434 c_u_x3214_ 1
     x434 c_u_x3215_ 1
     x434 c_u_x3216_ 1
     x434 c_u_x3217_ 1
     x434 c_u_x3218_ 1
     x435 c_e_x2493_ -1
     x435 c_u_x2569_ -1
     x435 c_u_x3185_ 1
     x435 c_u_x3208_ 1
     x435 c_u_x3209_ 1
     x435 c_u_x3213_ 1
     x435 c_u_x3214_ 1
     x435 c_u_x3215_ 1
     x435 c_u_x3216_ 1
     x435 c_u_x3217_ 1
     x435 c_u_x3218_ 1
     x436 c_e_x2493_ -1
     x436 c_u_x2570_ -1
     x436 c_u_x3186_ 1
     x436 c_u_x3204_ 1
     x436 c_u_x3209_ 1
     x436 c_u_x3210_ 1
     x436 c_u_x3214_ 1
     x436 c_u_x3215_ 1
     x436 c_u_x3216_ 1
     x436 c_u_x3217_ 1
     x436 c_u_x3218_ 1
     x437 c_e_x2493_ -1
     x437 c_u_x2571_ -1
     x437 c_u_x3187_ 1
     x437 c_u_x3200_ 1
     x437 c_u_x3204_ 1
     x437 c_u_x3205_ 1
     x437 c_u_x3209_ 1
     x437 c_u_x3210_ 1
     x437 c_u_x3211_ 1
     x437 c_u_x3215_ 1
     x437 c_u_x3216_ 1
     x437 c_u_x3217_ 1
     x437 c_u_x3218_ 1
     x438 c_e_x2493_ -1
     x438 c_u_x2588_ -1
     x438 c_u_x3188_ 1
     x438 c_u_x3202_ 1
     x438 c_u_x3203_ 1
     x438 c_u_x3206_ 1
     x438 c_u_x3207_ 1
     x438 c_u_x3208_ 1
     x438 c_u_x3212_ 1
     x438 c_u_x3213_ 1
     x438 c_u_x3214_ 1
     x438 c_u_x3216_ 1
     x438 c_u_x3217_ 1
     x438 c_u_x3218_ 1
     x439 c_e_x2493_ -1
     x439 c_u_x2589_ -1
     x439 c_u_x3189_ 1
     x439 c_u_x3203_ 1
     x439 c_u_x3207_ 1
     x439 c_u_x3208_ 1
     x439 c_u_x3213_ 1
     x439 c_u_x3214_ 1
     x439 c_u_x3217_ 1
     x439 c_u_x3218_ 1
     x440 c_e_x2493_ -1
     x440 c_u_x2590_ -1
     x440 c_u_x3208_ 1
     x440 c_u_x3214_ 1
     x440 c_u_x3218_ 1
     x441 c_e_x2493_ -1
     x441 c_u_x2591_ -1
     x441 c_u_x3190_ 1
     x441 c_u_x3204_ 1
     x441 c_u_x3209_ 1
     x441 c_u_x3215_ 1
     x442 c_e_x2493_ -1
     x442 c_u_x2592_ -1
     x442 c_u_x3191_ 1
     x442 c_u_x3200_ 1
     x442 c_u_x3204_ 1
     x442 c_u_x3205_ 1
     x442 c_u_x3209_ 1
     x442 c_u_x3210_ 1
     x442 c_u_x3215_ 1
     x442 c_u_x3216_ 1
     x443 c_e_x2493_ -1
     x443 c_u_x2609_ -1
     x443 c_u_x3192_ 1
     x443 c_u_x3201_ 1
     x443 c_u_x3202_ 1
     x443 c_u_x3203_ 1
     x443 c_u_x3206_ 1
     x443 c_u_x3207_ 1
     x443 c_u_x3208_ 1
     x443 c_u_x3212_ 1
     x443 c_u_x3213_ 1
     x443 c_u_x3214_ 1
     x443 c_u_x3217_ 1
     x443 c_u_x3218_ 1
     x444 c_e_x2493_ -1
     x444 c_u_x2610_ -1
     x444 c_u_x3193_ 1
     x444 c_u_x3202_ 1
     x444 c_u_x3203_ 1
     x444 c_u_x3207_ 1
     x444 c_u_x3208_ 1
     x444 c_u_x3213_ 1
     x444 c_u_x3214_ 1
     x444 c_u_x3218_ 1
     x445 c_e_x2493_ -1
     x445 c_u_x2611_ -1
     x445 c_u_x3194_ 1
     x445 c_u_x3203_ 1
     x445 c_u_x3208_ 1
     x445 c_u_x3214_ 1
     x446 c_e_x2493_ -1
     x446 c_u_x2612_ -1
     x446 c_u_x3195_ 1
     x446 c_u_x3200_ 1
     x446 c_u_x3204_ 1
     x446 c_u_x3209_ 1
     x447 c_e_x2493_ -1
     x447 c_u_x2613_ -1
     x447 c_u_x2770_ -1
     x447 c_u_x3196_ 1
     x447 c_u_x3200_ 1
     x447 c_u_x3201_ 1
     x447 c_u_x3204_ 1
     x447 c_u_x3205_ 1
     x447 c_u_x3209_ 1
     x447 c_u_x3210_ 1
     x447 c_u_x3215_ 1
     x448 c_e_x2493_ -1
     x448 c_u_x2633_ -1
     x448 c_u_x3197_ 1
     x448 c_u_x3200_ 1
     x448 c_u_x3201_ 1
     x448 c_u_x3202_ 1
     x448 c_u_x3203_ 1
     x448 c_u_x3206_ 1
     x448 c_u_x3207_ 1
     x448 c_u_x3208_ 1
     x448 c_u_x3213_ 1
     x448 c_u_x3214_ 1
     x448 c_u_x3218_ 1
     x449 c_e_x2493_ -1
     x449 c_u_x2634_ -1
     x449 c_u_x3198_ 1
     x449 c_u_x3200_ 1
     x449 c_u_x3201_ 1
     x449 c_u_x3202_ 1
     x449 c_u_x3203_ 1
     x449 c_u_x3204_ 1
     x449 c_u_x3207_ 1
     x449 c_u_x3208_ 1
     x449 c_u_x3214_ 1
     x450 c_e_x2493_ -1
     x450 c_u_x2635_ -1
     x450 c_u_x3199_ 1
     x450 c_u_x3200_ 1
     x450 c_u_x3201_ 1
     x450 c_u_x3202_ 1
     x450 c_u_x3203_ 1
     x450 c_u_x3204_ 1
     x450 c_u_x3205_ 1
     x450 c_u_x3208_ 1
     x450 c_u_x3209_ 1
     x451 c_e_x2495_ -1
     x451 c_u_x2568_ -1
     x451 c_u_x3200_ 1
     x451 c_u_x3222_ 1
     x451 c_u_x3223_ 1
     x451 c_u_x3227_ 1
     x451 c_u_x3228_ 1
     x451 c_u_x3231_ 1
     x451 c_u_x3232_ 1
     x451 c_u_x3233_ 1
     x451 c_u_x3234_ 1
     x451 c_u_x3235_ 1
     x451 c_u_x3236_ 1
     x451 c_u_x3237_ 1
     x451 c_u_x3238_ 1
     x451 c_u_x3239_ 1
     x451 c_u_x3266_ 1
     x451 c_u_x3267_ 1
     x452 c_e_x2495_ -1
     x452 c_u_x2569_ -1
     x452 c_u_x3201_ 1
     x452 c_u_x3223_ 1
     x452 c_u_x3228_ 1
     x452 c_u_x3232_ 1
     x452 c_u_x3233_ 1
     x452 c_u_x3234_ 1
     x452 c_u_x3235_ 1
     x452 c_u_x3236_ 1
     x452 c_u_x3237_ 1
     x452 c_u_x3238_ 1
     x452 c_u_x3239_ 1
     x453 c_e_x2495_ -1
     x453 c_u_x2570_ -1
     x453 c_u_x3202_ 1
     x453 c_u_x3229_ 1
     x453 c_u_x3233_ 1
     x453 c_u_x3234_ 1
     x453 c_u_x3235_ 1
     x453 c_u_x3236_ 1
     x453 c_u_x3237_ 1
     x453 c_u_x3238_ 1
     x453 c_u_x3239_ 1
     x454 c_e_x2495_ -1
     x454 c_u_x2571_ -1
     x454 c_u_x3203_ 1
     x454 c_u_x3219_ 1
     x454 c_u_x3224_ 1
     x454 c_u_x3229_ 1
     x454 c_u_x3230_ 1
     x454 c_u_x3234_ 1
     x454 c_u_x3235_ 1
     x454 c_u_x3236_ 1
     x454 c_u_x3237_ 1
     x454 c_u_x3238_ 1
     x454 c_u_x3239_ 1
     x455 c_e_x2495_ -1
     x455 c_u_x2588_ -1
     x455 c_u_x3204_ 1
     x455 c_u_x3221_ 1
     x455 c_u_x3222_ 1
     x455 c_u_x3223_ 1
     x455 c_u_x3226_ 1
     x455 c_u_x3227_ 1
     x455 c_u_x3228_ 1
     x455 c_u_x3231_ 1
     x455 c_u_x3232_ 1
     x455 c_u_x3233_ 1
     x455 c_u_x3235_ 1
     x455 c_u_x3236_ 1
     x455 c_u_x3237_ 1
     x455 c_u_x3238_ 1
     x455 c_u_x3239_ 1
     x455 c_u_x3264_ 1
     x455 c_u_x3265_ 1
     x455 c_u_x3266_ 1
     x455 c_u_x3267_ 1
     x456 c_e_x2495_ -1
     x456 c_u_x2589_ -1
     x456 c_u_x3205_ 1
     x456 c_u_x3222_ 1
     x456 c_u_x3223_ 1
     x456 c_u_x3227_ 1
     x456 c_u_x3228_ 1
     x456 c_u_x3232_ 1
     x456 c_u_x3233_ 1
     x456 c_u_x3236_ 1
     x456 c_u_x3237_ 1
     x456 c_u_x3238_ 1
     x456 c_u_x3239_ 1
     x457 c_e_x2495_ -1
     x457 c_u_x2590_ -1
     x457 c_u_x3223_ 1
     x457 c_u_x3228_ 1
     x457 c_u_x3233_ 1
     x457 c_u_x3237_ 1
     x457 c_u_x3238_ 1
     x457 c_u_x3239_ 1
     x458 c_e_x2495_ -1
     x458 c_u_x2591_ -1
     x458 c_u_x3206_ 1
     x458 c_u_x3234_ 1
     x458 c_u_x3238_ 1
     x458 c_u_x3239_ 1
     x459 c_e_x2495_ -1
     x459 c_u_x2592_ -1
     x459 c_u_x3207_ 1
     x459 c_u_x3219_ 1
     x459 c_u_x3224_ 1
     x459 c_u_x3229_ 1
     x459 c_u_x3234_ 1
     x459 c_u_x3235_ 1
     x459 c_u_x3239_ 1
     x460 c_e_x2495_ -1
     x460 c_u_x2593_ -1
     x460 c_u_x3208_ 1
     x460 c_u_x3219_ 1
     x460 c_u_x3220_ 1
     x460 c_u_x3224_ 1
     x460 c_u_x3225_ 1
     x460 c_u_x3229_ 1
     x460 c_u_x3230_ 1
     x460 c_u_x3234_ 1
     x460 c_u_x3235_ 1
     x460 c_u_x3236_ 1
     x460 c_u_x3239_ 1
     x461 c_e_x2495_ -1
     x461 c_u_x2609_ -1
     x461 c_u_x3209_ 1
     x461 c_u_x3220_ 1
     x461 c_u_x3221_ 1
     x461 c_u_x3222_ 1
     x461 c_u_x3223_ 1
     x461 c_u_x3226_ 1
     x461 c_u_x3227_ 1
     x461 c_u_x3228_ 1
     x461 c_u_x3231_ 1
     x461 c_u_x3232_ 1
     x461 c_u_x3233_ 1
     x461 c_u_x3236_ 1
     x461 c_u_x3237_ 1
     x461 c_u_x3238_ 1
     x461 c_u_x3239_ 1
     x461 c_u_x3264_ 1
     x461 c_u_x3265_ 1
     x461 c_u_x3266_ 1
     x462 c_e_x2495_ -1
     x462 c_u_x2610_ -1
     x462 c_u_x3210_ 1
     x462 c_u_x3221_ 1
     x462 c_u_x3222_ 1
     x462 c_u_x3223_ 1
     x462 c_u_x3227_ 1
     x462 c_u_x3228_ 1
     x462 c_u_x3232_ 1
     x462 c_u_x3233_ 1
     x462 c_u_x3237_ 1
     x462 c_u_x3238_ 1
     x462 c_u_x3239_ 1
     x463 c_e_x2495_ -1
     x463 c_u_x2611_ -1
     x463 c_u_x3211_ 1
     x463 c_u_x3222_ 1
     x463 c_u_x3223_ 1
     x463 c_u_x3228_ 1
     x463 c_u_x3233_ 1
     x463 c_u_x3238_ 1
     x464 c_e_x2495_ -1
     x464 c_u_x2612_ -1
     x464 c_u_x3212_ 1
     x464 c_u_x3219_ 1
     x464 c_u_x3223_ 1
     x465 c_e_x2495_ -1
     x465 c_u_x2613_ -1
     x465 c_u_x2770_ -1
     x465 c_u_x3213_ 1
     x465 c_u_x3219_ 1
     x465 c_u_x3220_ 1
     x465 c_u_x3224_ 1
     x465 c_u_x3229_ 1
     x465 c_u_x3234_ 1
     x466 c_e_x2495_ -1
     x466 c_u_x2614_ -1
     x466 c_u_x3214_ 1
     x466 c_u_x3219_ 1
     x466 c_u_x3220_ 1
     x466 c_u_x3221_ 1
     x466 c_u_x3224_ 1
     x466 c_u_x3225_ 1
     x466 c_u_x3229_ 1
     x466 c_u_x3230_ 1
     x466 c_u_x3234_ 1
     x466 c_u_x3235_ 1
     x466 c_u_x3239_ 1
     x467 c_e_x2495_ -1
     x467 c_u_x2633_ -1
     x467 c_u_x3215_ 1
     x467 c_u_x3219_ 1
     x467 c_u_x3220_ 1
     x467 c_u_x3221_ 1
     x467 c_u_x3222_ 1
     x467 c_u_x3223_ 1
     x467 c_u_x3226_ 1
     x467 c_u_x3227_ 1
     x467 c_u_x3228_ 1
     x467 c_u_x3232_ 1
     x467 c_u_x3233_ 1
     x467 c_u_x3237_ 1
     x467 c_u_x3238_ 1
     x468 c_e_x2495_ -1
     x468 c_u_x2634_ -1
     x468 c_u_x3216_ 1
     x468 c_u_x3219_ 1
     x468 c_u_x3220_ 1
     x468 c_u_x3221_ 1
     x468 c_u_x3222_ 1
     x468 c_u_x3223_ 1
     x468 c_u_x3227_ 1
     x468 c_u_x3228_ 1
     x468 c_u_x3233_ 1
     x468 c_u_x3238_ 1
     x469 c_e_x2495_ -1
     x469 c_u_x2635_ -1
     x469 c_u_x3217_ 1
     x469 c_u_x3219_ 1
     x469 c_u_x3220_ 1
     x469 c_u_x3221_ 1
     x469 c_u_x3222_ 1
     x469 c_u_x3223_ 1
     x469 c_u_x3224_ 1
     x469 c_u_x3228_ 1
     x470 c_e_x2495_ -1
     x470 c_u_x2636_ -1
     x470 c_u_x2770_ -1
     x470 c_u_x3218_ 1
     x470 c_u_x3219_ 1
     x470 c_u_x3220_ 1
     x470 c_u_x3221_ 1
     x470 c_u_x3222_ 1
     x470 c_u_x3223_ 1
     x470 c_u_x3224_ 1
     x470 c_u_x3225_ 1
     x470 c_u_x3229_ 1
     x470 c_u_x3234_ 1
     x471 c_e_x2497_ -1
     x471 c_u_x2568_ -1
     x471 c_u_x3219_ 1
     x471 c_u_x3243_ 1
     x471 c_u_x3244_ 1
     x471 c_u_x3247_ 1
     x471 c_u_x3248_ 1
     x471 c_u_x3249_ 1
     x471 c_u_x3252_ 1
     x471 c_u_x3253_ 1
     x471 c_u_x3254_ 1
     x471 c_u_x3255_ 1
     x471 c_u_x3256_ 1
     x471 c_u_x3257_ 1
     x471 c_u_x3258_ 1
     x471 c_u_x3259_ 1
     x471 c_u_x3260_ 1
     x471 c_u_x3261_ 1
     x471 c_u_x3262_ 1
     x471 c_u_x3263_ 1
     x471 c_u_x3290_ 1
     x471 c_u_x3291_ 1
     x471 c_u_x3292_ 1
     x472 c_e_x2497_ -1
     x472 c_u_x2569_ -1
     x472 c_u_x3220_ 1
     x472 c_u_x3244_ 1
     x472 c_u_x3248_ 1
     x472 c_u_x3249_ 1
     x472 c_u_x3253_ 1
     x472 c_u_x3254_ 1
     x472 c_u_x3255_ 1
     x472 c_u_x3256_ 1
     x472 c_u_x3257_ 1
     x472 c_u_x3258_ 1
     x472 c_u_x3259_ 1
     x472 c_u_x3260_ 1
     x472 c_u_x3261_ 1
     x472 c_u_x3262_ 1
     x472 c_u_x3263_ 1
     x472 c_u_x3292_ 1
     x473 c_e_x2497_ -1
     x473 c_u_x2570_ -1
     x473 c_u_x3221_ 1
     x473 c_u_x3249_ 1
     x473 c_u_x3250_ 1
     x473 c_u_x3254_ 1
     x473 c_u_x3255_ 1
     x473 c_u_x3256_ 1
     x473 c_u_x3257_ 1
     x473 c_u_x3258_ 1
     x473 c_u_x3259_ 1
     x473 c_u_x3260_ 1
     x473 c_u_x3261_ 1
     x473 c_u_x3262_ 1
     x473 c_u_x3263_ 1
     x474 c_e_x2497_ -1
     x474 c_u_x2571_ -1
     x474 c_u_x3222_ 1
     x474 c_u_x3250_ 1
     x474 c_u_x3251_ 1
     x474 c_u_x3255_ 1
     x474 c_u_x3256_ 1
     x474 c_u_x3257_ 1
     x474 c_u_x3258_ 1
     x474 c_u_x3259_ 1
     x474 c_u_x3260_ 1
     x474 c_u_x3261_ 1
     x474 c_u_x3262_ 1
     x474 c_u_x3263_ 1
     x475 c_e_x2497_ -1
     x475 c_u_x2572_ -1
     x475 c_u_x3223_ 1
     x475 c_u_x3241_ 1
     x475 c_u_x3245_ 1
     x475 c_u_x3250_ 1
     x475 c_u_x3251_ 1
     x475 c_u_x3252_ 1
     x475 c_u_x3256_ 1
     x475 c_u_x3257_ 1
     x475 c_u_x3258_ 1
     x475 c_u_x3259_ 1
     x475 c_u_x3260_ 1
     x475 c_u_x3261_ 1
     x475 c_u_x3262_ 1
     x475 c_u_x3263_ 1
     x476 c_e_x2497_ -1
     x476 c_u_x2589_ -1
     x476 c_u_x3224_ 1
     x476 c_u_x3243_ 1
     x476 c_u_x3244_ 1
     x476 c_u_x3247_ 1
     x476 c_u_x3248_ 1
     x476 c_u_x3249_ 1
     x476 c_u_x3253_ 1
     x476 c_u_x3254_ 1
     x476 c_u_x3255_ 1
     x476 c_u_x3257_ 1
     x476 c_u_x3258_ 1
     x476 c_u_x3259_ 1
     x476 c_u_x3260_ 1
     x476 c_u_x3261_ 1
     x476 c_u_x3262_ 1
     x476 c_u_x3263_ 1
     x476 c_u_x3292_ 1
     x477 c_e_x2497_ -1
     x477 c_u_x2590_ -1
     x477 c_u_x3225_ 1
     x477 c_u_x3244_ 1
     x477 c_u_x3248_ 1
     x477 c_u_x3249_ 1
     x477 c_u_x3254_ 1
     x477 c_u_x3255_ 1
     x477 c_u_x3258_ 1
     x477 c_u_x3259_ 1
     x477 c_u_x3260_ 1
     x477 c_u_x3261_ 1
     x477 c_u_x3262_ 1
     x477 c_u_x3263_ 1
     x478 c_e_x2497_ -1
     x478 c_u_x2591_ -1
     x478 c_u_x3226_ 1
     x478 c_u_x3249_ 1
     x478 c_u_x3255_ 1
     x478 c_u_x3259_ 1
     x478 c_u_x3260_ 1
     x478 c_u_x3261_ 1
     x478 c_u_x3262_ 1
     x478 c_u_x3263_ 1
     x479 c_e_x2497_ -1
     x479 c_u_x2592_ -1
     x479 c_u_x3227_ 1
     x479 c_u_x3250_ 1
     x479 c_u_x3256_ 1
     x479 c_u_x3260_ 1
     x479 c_u_x3261_ 1
     x479 c_u_x3262_ 1
     x479 c_u_x3263_ 1
     x480 c_e_x2497_ -1
     x480 c_u_x2593_ -1
     x480 c_u_x3228_ 1
     x480 c_u_x3241_ 1
     x480 c_u_x3245_ 1
     x480 c_u_x3250_ 1
     x480 c_u_x3251_ 1
     x480 c_u_x3256_ 1
     x480 c_u_x3257_ 1
     x480 c_u_x3261_ 1
     x480 c_u_x3262_ 1
     x480 c_u_x3263_ 1
     x481 c_e_x2497_ -1
     x481 c_u_x2610_ -1
     x481 c_u_x3229_ 1
     x481 c_u_x3242_ 1
     x481 c_u_x3243_ 1
     x481 c_u_x3244_ 1
     x481 c_u_x3247_ 1
     x481 c_u_x3248_ 1
     x481 c_u_x3249_ 1
     x481 c_u_x3253_ 1
     x481 c_u_x3254_ 1
     x481 c_u_x3255_ 1
     x481 c_u_x3258_ 1
     x481 c_u_x3259_ 1
     x481 c_u_x3260_ 1
     x481 c_u_x3261_ 1
     x481 c_u_x3262_ 1
     x481 c_u_x3263_ 1
     x482 c_e_x2497_ -1
     x482 c_u_x2611_ -1
     x482 c_u_x3230_ 1
     x482 c_u_x3243_ 1
     x482 c_u_x3244_ 1
     x482 c_u_x3248_ 1
     x482 c_u_x3249_ 1
     x482 c_u_x3254_ 1
     x482 c_u_x3255_ 1
     x482 c_u_x3259_ 1
     x482 c_u_x3260_ 1
     x482 c_u_x3262_ 1
     x482 c_u_x3263_ 1
     x483 c_e_x2497_ -1
     x483 c_u_x2612_ -1
     x483 c_u_x3231_ 1
     x483 c_u_x3244_ 1
     x483 c_u_x3249_ 1
     x483 c_u_x3255_ 1
     x483 c_u_x3260_ 1
     x483 c_u_x3263_ 1
     x484 c_e_x2497_ -1
     x484 c_u_x2613_ -1
     x484 c_u_x2770_ -1
     x484 c_u_x3232_ 1
     x484 c_u_x3241_ 1
     x484 c_u_x3250_ 1
     x485 c_e_x2497_ -1
     x485 c_u_x2614_ -1
     x485 c_u_x3233_ 1
     x485 c_u_x3241_ 1
     x485 c_u_x3242_ 1
     x485 c_u_x3245_ 1
     x485 c_u_x3250_ 1
     x485 c_u_x3251_ 1
     x485 c_u_x3256_ 1
     x485 c_u_x3261_ 1
     x486 c_e_x2497_ -1
     x486 c_u_x2633_ -1
     x486 c_u_x3234_ 1
     x486 c_u_x3241_ 1
     x486 c_u_x3242_ 1
     x486 c_u_x3243_ 1
     x486 c_u_x3244_ 1
     x486 c_u_x3246_ 1
     x486 c_u_x3247_ 1
     x486 c_u_x3248_ 1
     x486 c_u_x3249_ 1
     x486 c_u_x3253_ 1
     x486 c_u_x3254_ 1
     x486 c_u_x3255_ 1
     x486 c_u_x3258_ 1
     x486 c_u_x3259_ 1
     x486 c_u_x3260_ 1
     x486 c_u_x3262_ 1
     x486 c_u_x3263_ 1
     x487 c_e_x2497_ -1
     x487 c_u_x2634_ -1
     x487 c_u_x3235_ 1
     x487 c_u_x3241_ 1
     x487 c_u_x3242_ 1
     x487 c_u_x3243_ 1
     x487 c_u_x3244_ 1
     x487 c_u_x3247_ 1
     x487 c_u_x3248_ 1
     x487 c_u_x3249_ 1
     x487 c_u_x3254_ 1
     x487 c_u_x3255_ 1
     x487 c_u_x3259_ 1
     x487 c_u_x3260_ 1
     x487 c_u_x3263_ 1
     x488 c_e_x2497_ -1
     x488 c_u_x2635_ -1
     x488 c_u_x3236_ 1
     x488 c_u_x3241_ 1
     x488 c_u_x3242_ 1
     x488 c_u_x3243_ 1
     x488 c_u_x3244_ 1
     x488 c_u_x3248_ 1
     x488 c_u_x3249_ 1
     x488 c_u_x3255_ 1
     x488 c_u_x3260_ 1
     x489 c_e_x2497_ -1
     x489 c_u_x2636_ -1
     x489 c_u_x2770_ -1
     x489 c_u_x3237_ 1
     x489 c_u_x3241_ 1
     x489 c_u_x3242_ 1
     x489 c_u_x3243_ 1
     x489 c_u_x3244_ 1
     x489 c_u_x3245_ 1
     x489 c_u_x3249_ 1
     x489 c_u_x3250_ 1
     x490 c_e_x2497_ -1
     x490 c_u_x2637_ -1
     x490 c_u_x3238_ 1
     x490 c_u_x3240_ 1
     x490 c_u_x3241_ 1
     x490 c_u_x3242_ 1
     x490 c_u_x3243_ 1
     x490 c_u_x3244_ 1
     x490 c_u_x3245_ 1
     x490 c_u_x3246_ 1
     x490 c_u_x3250_ 1
     x490 c_u_x3251_ 1
     x490 c_u_x3256_ 1
     x491 c_e_x2497_ -1
     x491 c_u_x2651_ -1
     x491 c_u_x3239_ 1
     x491 c_u_x3241_ 1
     x491 c_u_x3242_ 1
     x491 c_u_x3243_ 1
     x491 c_u_x3244_ 1
     x491 c_u_x3245_ 1
     x491 c_u_x3246_ 1
     x491 c_u_x3247_ 1
     x491 c_u_x3248_ 1
     x491 c_u_x3249_ 1
     x491 c_u_x3250_ 1
     x491 c_u_x3254_ 1
     x491 c_u_x3255_ 1
     x491 c_u_x3260_ 1
     x492 c_e_x2499_ -1
     x492 c_u_x2569_ -1
     x492 c_u_x3241_ 1
     x492 c_u_x3270_ 1
     x492 c_u_x3274_ 1
     x492 c_u_x3275_ 1
     x492 c_u_x3278_ 1
     x492 c_u_x3279_ 1
     x492 c_u_x3280_ 1
     x492 c_u_x3281_ 1
     x492 c_u_x3282_ 1
     x492 c_u_x3283_ 1
     x492 c_u_x3284_ 1
     x492 c_u_x3285_ 1
     x492 c_u_x3286_ 1
     x492 c_u_x3287_ 1
     x492 c_u_x3288_ 1
     x492 c_u_x3289_ 1
     x493 c_e_x2499_ -1
     x493 c_u_x2570_ -1
     x493 c_u_x3242_ 1
     x493 c_u_x3275_ 1
     x493 c_u_x3279_ 1
     x493 c_u_x3280_ 1
     x493 c_u_x3281_ 1
     x493 c_u_x3282_ 1
     x493 c_u_x3283_ 1
     x493 c_u_x3284_ 1
     x493 c_u_x3285_ 1
     x493 c_u_x3286_ 1
     x493 c_u_x3287_ 1
     x493 c_u_x3288_ 1
     x493 c_u_x3289_ 1
     x494 c_e_x2499_ -1
     x494 c_u_x2571_ -1
     x494 c_u_x3243_ 1
     x494 c_u_x3276_ 1
     x494 c_u_x3280_ 1
     x494 c_u_x3281_ 1
     x494 c_u_x3282_ 1
     x494 c_u_x3283_ 1
     x494 c_u_x3284_ 1
     x494 c_u_x3285_ 1
     x494 c_u_x3286_ 1
     x494 c_u_x3287_ 1
     x494 c_u_x3288_ 1
     x494 c_u_x3289_ 1
     x495 c_e_x2499_ -1
     x495 c_u_x2572_ -1
     x495 c_u_x3244_ 1
     x495 c_u_x3271_ 1
     x495 c_u_x3276_ 1
     x495 c_u_x3277_ 1
     x495 c_u_x3281_ 1
     x495 c_u_x3282_ 1
     x495 c_u_x3283_ 1
     x495 c_u_x3284_ 1
     x495 c_u_x3285_ 1
     x495 c_u_x3286_ 1
     x495 c_u_x3287_ 1
     x495 c_u_x3288_ 1
     x495 c_u_x3289_ 1
     x496 c_e_x2499_ -1
     x496 c_u_x2590_ -1
     x496 c_u_x3245_ 1
     x496 c_u_x3270_ 1
     x496 c_u_x3274_ 1
     x496 c_u_x3275_ 1
     x496 c_u_x3279_ 1
     x496 c_u_x3280_ 1
     x496 c_u_x3283_ 1
     x496 c_u_x3284_ 1
     x496 c_u_x3285_ 1
     x496 c_u_x3286_ 1
     x496 c_u_x3287_ 1
     x496 c_u_x3288_ 1
     x496 c_u_x3289_ 1
     x497 c_e_x2499_ -1
     x497 c_u_x2591_ -1
     x497 c_u_x3246_ 1
     x497 c_u_x3275_ 1
     x497 c_u_x3280_ 1
     x497 c_u_x3284_ 1
     x497 c_u_x3285_ 1
     x497 c_u_x3286_ 1
     x497 c_u_x3287_ 1
     x497 c_u_x3288_ 1
     x497 c_u_x3289_ 1
     x498 c_e_x2499_ -1
     x498 c_u_x2592_ -1
     x498 c_u_x3247_ 1
     x498 c_u_x3281_ 1
     x498 c_u_x3285_ 1
     x498 c_u_x3286_ 1
     x498 c_u_x3287_ 1
     x498 c_u_x3288_ 1
     x498 c_u_x3289_ 1
     x499 c_e_x2499_ -1
     x499 c_u_x2593_ -1
     x499 c_u_x3248_ 1
     x499 c_u_x3271_ 1
     x499 c_u_x3276_ 1
     x499 c_u_x3281_ 1
     x499 c_u_x3282_ 1
     x499 c_u_x3286_ 1
     x499 c_u_x3287_ 1
     x499 c_u_x3288_ 1
     x499 c_u_x3289_ 1
     x500 c_e_x2499_ -1
     x500 c_u_x2594_ -1
     x500 c_u_x3249_ 1
     x500 c_u_x3264_ 1
     x500 c_u_x3268_ 1
     x500 c_u_x3271_ 1
     x500 c_u_x3272_ 1
     x500 c_u_x3276_ 1
     x500 c_u_x3277_ 1
     x500 c_u_x3281_ 1
     x500 c_u_x3282_ 1
     x500 c_u_x3283_ 1
     x500 c_u_x3286_ 1
     x500 c_u_x3287_ 1
     x500 c_u_x3288_ 1
     x500 c_u_x3289_ 1
     x501 c_e_x2499_ -1
     x501 c_u_x2610_ -1
     x501 c_u_x3250_ 1
     x501 c_u_x3268_ 1
     x501 c_u_x3269_ 1
     x501 c_u_x3270_ 1
     x501 c_u_x3273_ 1
     x501 c_u_x3274_ 1
     x501 c_u_x3275_ 1
     x501 c_u_x3278_ 1
     x501 c_u_x3279_ 1
     x501 c_u_x3280_ 1
     x501 c_u_x3283_ 1
     x501 c_u_x3284_ 1
     x501 c_u_x3285_ 1
     x501 c_u_x3286_ 1
     x501 c_u_x3287_ 1
     x501 c_u_x3288_ 1
     x501 c_u_x3289_ 1
     x502 c_e_x2499_ -1
     x502 c_u_x2611_ -1
     x502 c_u_x3251_ 1
     x502 c_u_x3269_ 1
     x502 c_u_x3270_ 1
     x502 c_u_x3274_ 1
     x502 c_u_x3275_ 1
     x502 c_u_x3279_ 1
     x502 c_u_x3280_ 1
     x502 c_u_x3284_ 1
     x502 c_u_x3285_ 1
     x502 c_u_x3287_ 1
     x502 c_u_x3288_ 1
     x502 c_u_x3289_ 1
     x503 c_e_x2499_ -1
     x503 c_u_x2612_ -1
     x503 c_u_x3252_ 1
     x503 c_u_x3270_ 1
     x503 c_u_x3275_ 1
     x503 c_u_x3280_ 1
     x503 c_u_x3285_ 1
     x503 c_u_x3288_ 1
     x503 c_u_x3289_ 1
     x504 c_e_x2499_ -1
     x504 c_u_x2613_ -1
     x504 c_u_x2770_ -1
     x504 c_u_x3253_ 1
     x504 c_u_x3289_ 1
     x505 c_e_x2499_ -1
     x505 c_u_x2614_ -1
     x505 c_u_x3254_ 1
     x505 c_u_x3268_ 1
     x505 c_u_x3271_ 1
     x505 c_u_x3276_ 1
     x505 c_u_x3281_ 1
     x505 c_u_x3286_ 1
     x506 c_e_x2499_ -1
     x506 c_u_x2615_ -1
     x506 c_u_x3255_ 1
     x506 c_u_x3265_ 1
     x506 c_u_x3268_ 1
     x506 c_u_x3269_ 1
     x506 c_u_x3271_ 1
     x506 c_u_x3272_ 1
     x506 c_u_x3276_ 1
     x506 c_u_x3277_ 1
     x506 c_u_x3281_ 1
     x506 c_u_x3282_ 1
     x506 c_u_x3286_ 1
     x506 c_u_x3287_ 1
     x507 c_e_x2499_ -1
     x507 c_u_x2634_ -1
     x507 c_u_x3256_ 1
     x507 c_u_x3268_ 1
     x507 c_u_x3269_ 1
     x507 c_u_x3270_ 1
     x507 c_u_x3273_ 1
     x507 c_u_x3274_ 1
     x507 c_u_x3275_ 1
     x507 c_u_x3279_ 1
     x507 c_u_x3280_ 1
     x507 c_u_x3284_ 1
     x507 c_u_x3285_ 1
     x507 c_u_x3288_ 1
     x507 c_u_x3289_ 1
     x508 c_e_x2499_ -1
     x508 c_u_x2635_ -1
     x508 c_u_x3257_ 1
     x508 c_u_x3268_ 1
     x508 c_u_x3269_ 1
     x508 c_u_x3270_ 1
     x508 c_u_x3274_ 1
     x508 c_u_x3275_ 1
     x508 c_u_x3280_ 1
     x508 c_u_x3285_ 1
     x508 c_u_x3289_ 1
     x509 c_e_x2499_ -1
     x509 c_u_x2636_ -1
     x509 c_u_x2770_ -1
     x509 c_u_x3258_ 1
     x509 c_u_x3268_ 1
     x509 c_u_x3269_ 1
     x509 c_u_x3270_ 1
     x509 c_u_x3271_ 1
     x509 c_u_x3275_ 1
     x510 c_e_x2499_ -1
     x510 c_u_x2637_ -1
     x510 c_u_x3259_ 1
     x510 c_u_x3268_ 1
     x510 c_u_x3269_ 1
     x510 c_u_x3270_ 1
     x510 c_u_x3271_ 1
     x510 c_u_x3272_ 1
     x510 c_u_x3276_ 1
     x510 c_u_x3281_ 1
     x511 c_e_x2499_ -1
     x511 c_u_x2638_ -1
     x511 c_u_x2761_ -1
     x511 c_u_x3260_ 1
     x511 c_u_x3266_ 1
     x511 c_u_x3268_ 1
     x511 c_u_x3269_ 1
     x511 c_u_x3270_ 1
     x511 c_u_x3271_ 1
     x511 c_u_x3272_ 1
     x511 c_u_x3273_ 1
     x511 c_u_x3276_ 1
     x511 c_u_x3277_ 1
     x511 c_u_x3281_ 1
     x511 c_u_x3282_ 1
     x511 c_u_x3286_ 1
     x512 c_e_x2499_ -1
     x512 c_u_x2651_ -1
     x512 c_u_x3261_ 1
     x512 c_u_x3268_ 1
     x512 c_u_x3269_ 1
     x512 c_u_x3270_ 1
     x512 c_u_x3271_ 1
     x512 c_u_x3272_ 1
     x512 c_u_x3273_ 1
     x512 c_u_x3274_ 1
     x512 c_u_x3275_ 1
     x512 c_u_x3279_ 1
     x512 c_u_x3280_ 1
     x512 c_u_x3285_ 1
     x512 c_u_x3289_ 1
     x513 c_e_x2499_ -1
     x513 c_u_x2652_ -1
     x513 c_u_x3262_ 1
     x513 c_u_x3268_ 1
     x513 c_u_x3269_ 1
     x513 c_u_x3270_ 1
     x513 c_u_x3271_ 1
     x513 c_u_x3272_ 1
     x513 c_u_x3273_ 1
     x513 c_u_x3274_ 1
     x513 c_u_x3275_ 1
     x513 c_u_x3276_ 1
     x513 c_u_x3280_ 1
     x514 c_e_x2499_ -1
     x514 c_u_x2653_ -1
     x514 c_u_x3263_ 1
     x514 c_u_x3267_ 1
     x514 c_u_x3268_ 1
     x514 c_u_x3269_ 1
     x514 c_u_x3270_ 1
     x514 c_u_x3271_ 1
     x514 c_u_x3272_ 1
     x514 c_u_x3273_ 1
     x514 c_u_x3274_ 1
     x514 c_u_x3275_ 1
     x514 c_u_x3276_ 1
     x514 c_u_x3277_ 1
     x514 c_u_x3281_ 1
     x515 c_e_x2501_ -1
     x515 c_u_x2570_ -1
     x515 c_u_x3268_ 1
     x516 c_e_x2501_ -1
     x516 c_u_x2571_ -1
     x516 c_u_x3269_ 1
     x517 c_e_x2501_ -1
     x517 c_u_x2572_ -1
     x517 c_u_x3270_ 1
     x518 c_e_x2501_ -1
     x518 c_u_x2590_ -1
     x518 c_u_x3271_ 1
     x519 c_e_x2501_ -1
     x519 c_u_x2591_ -1
     x519 c_u_x3272_ 1
     x520 c_e_x2501_ -1
     x520 c_u_x2592_ -1
     x520 c_u_x3273_ 1
     x521 c_e_x2501_ -1
     x521 c_u_x2593_ -1
     x521 c_u_x3274_ 1
     x522 c_e_x2501_ -1
     x522 c_u_x2594_ -1
     x522 c_u_x3275_ 1
     x523 c_e_x2501_ -1
     x523 c_u_x2611_ -1
     x523 c_u_x3276_ 1
     x524 c_e_x2501_ -1
     x524 c_u_x2612_ -1
     x524 c_u_x3277_ 1
     x525 c_e_x2501_ -1
     x525 c_u_x2613_ -1
     x525 c_u_x2770_ -1
     x525 c_u_x3278_ 1
     x526 c_e_x2501_ -1
     x526 c_u_x2614_ -1
     x526 c_u_x3279_ 1
     x527 c_e_x2501_ -1
     x527 c_u_x2615_ -1
     x527 c_u_x3280_ 1
     x528 c_e_x2501_ -1
     x528 c_u_x2634_ -1
     x528 c_u_x3281_ 1
     x529 c_e_x2501_ -1
     x529 c_u_x2635_ -1
     x529 c_u_x3282_ 1
     x530 c_e_x2501_ -1
     x530 c_u_x2636_ -1
     x530 c_u_x2770_ -1
     x530 c_u_x3283_ 1
     x531 c_e_x2501_ -1
     x531 c_u_x2637_ -1
     x531 c_u_x3284_ 1
     x532 c_e_x2501_ -1
     x532 c_u_x2638_ -1
     x532 c_u_x2761_ -1
     x532 c_u_x3285_ 1
     x532 c_u_x3290_ 1
     x533 c_e_x2501_ -1
     x533 c_u_x2651_ -1
     x533 c_u_x3286_ 1
     x534 c_e_x2501_ -1
     x534 c_u_x2652_ -1
     x534 c_u_x3287_ 1
     x535 c_e_x2501_ -1
     x535 c_u_x2653_ -1
     x535 c_u_x3288_ 1
     x535 c_u_x3291_ 1
     x536 c_e_x2501_ -1
     x536 c_u_x2654_ -1
     x536 c_u_x3289_ 1
     x536 c_u_x3292_ 1
     x537 c_e_x2503_ -1
     x537 c_u_x2573_ -1
     x537 c_u_x3297_ 1
     x537 c_u_x3302_ 1
     x537 c_u_x3303_ 1
     x537 c_u_x3307_ 1
     x537 c_u_x3308_ 1
     x537 c_u_x3309_ 1
     x537 c_u_x3310_ 1
     x537 c_u_x3311_ 1
     x538 c_e_x2503_ -1
     x538 c_u_x2574_ -1
     x538 c_u_x3303_ 1
     x538 c_u_x3304_ 1
     x538 c_u_x3308_ 1
     x538 c_u_x3309_ 1
     x538 c_u_x3310_ 1
     x538 c_u_x3311_ 1
     x539 c_e_x2503_ -1
     x539 c_u_x2575_ -1
     x539 c_u_x3293_ 1
     x539 c_u_x3298_ 1
     x539 c_u_x3304_ 1
     x539 c_u_x3305_ 1
     x539 c_u_x3309_ 1
     x539 c_u_x3310_ 1
     x539 c_u_x3311_ 1
     x542 c_e_x2503_ -1
     x542 c_u_x2594_ -1
     x542 c_u_x3297_ 1
     x542 c_u_x3302_ 1
     x542 c_u_x3303_ 1
     x542 c_u_x3308_ 1
     x542 c_u_x3311_ 1
     x543 c_e_x2503_ -1
     x543 c_u_x2595_ -1
     x543 c_u_x3303_ 1
     x544 c_e_x2503_ -1
     x544 c_u_x2596_ -1
     x544 c_u_x3293_ 1
     x544 c_u_x3298_ 1
     x544 c_u_x3304_ 1
     x544 c_u_x3309_ 1
     x547 c_e_x2503_ -1
     x547 c_u_x2615_ -1
     x547 c_u_x3296_ 1
     x547 c_u_x3297_ 1
     x547 c_u_x3302_ 1
     x547 c_u_x3303_ 1
     x547 c_u_x3308_ 1
     x548 c_e_x2503_ -1
     x548 c_u_x2616_ -1
     x548 c_u_x3293_ 1
     x548 c_u_x3297_ 1
     x548 c_u_x3303_ 1
     x549 c_e_x2503_ -1
     x549 c_u_x2617_ -1
     x549 c_u_x3293_ 1
     x549 c_u_x3294_ 1
     x549 c_u_x3298_ 1
     x549 c_u_x3304_ 1
     x552 c_e_x2503_ -1
     x552 c_u_x2638_ -1
     x552 c_u_x2761_ -1
     x552 c_u_x3293_ 1
     x552 c_u_x3294_ 1
     x552 c_u_x3295_ 1
     x552 c_u_x3296_ 1
     x552 c_u_x3297_ 1
     x552 c_u_x3301_ 1
     x552 c_u_x3302_ 1
     x552 c_u_x3303_ 1
     x552 c_u_x3308_ 1
     x553 c_e_x2503_ -1
     x553 c_u_x2639_ -1
     x553 c_u_x2761_ -1
     x553 c_u_x3293_ 1
     x553 c_u_x3294_ 1
     x553 c_u_x3295_ 1
     x553 c_u_x3296_ 1
     x553 c_u_x3297_ 1
     x553 c_u_x3298_ 1
     x553 c_u_x3302_ 1
     x553 c_u_x3303_ 1
     x556 c_e_x2504_ -1
     x556 c_u_x2572_ -1
     x556 c_u_x3293_ 1
     x556 c_u_x3315_ 1
     x556 c_u_x3316_ 1
     x556 c_u_x3320_ 1
     x556 c_u_x3321_ 1
     x556 c_u_x3324_ 1
     x556 c_u_x3325_ 1
     x556 c_u_x3326_ 1
     x556 c_u_x3327_ 1
     x556 c_u_x3328_ 1
     x556 c_u_x3329_ 1
     x556 c_u_x3330_ 1
     x557 c_e_x2504_ -1
     x557 c_u_x2573_ -1
     x557 c_u_x3294_ 1
     x557 c_u_x3316_ 1
     x557 c_u_x3321_ 1
     x557 c_u_x3325_ 1
     x557 c_u_x3326_ 1
     x557 c_u_x3327_ 1
     x557 c_u_x3328_ 1
     x557 c_u_x3329_ 1
     x557 c_u_x3330_ 1
     x558 c_e_x2504_ -1
     x558 c_u_x2574_ -1
     x558 c_u_x3295_ 1
     x558 c_u_x3322_ 1
     x558 c_u_x3326_ 1
     x558 c_u_x3327_ 1
     x558 c_u_x3328_ 1
     x558 c_u_x3329_ 1
     x558 c_u_x3330_ 1
     x559 c_e_x2504_ -1
     x559 c_u_x2575_ -1
     x559 c_u_x3296_ 1
     x559 c_u_x3312_ 1
     x559 c_u_x3317_ 1
     x559 c_u_x3322_ 1
     x559 c_u_x3323_ 1
     x559 c_u_x3327_ 1
     x559 c_u_x3328_ 1
     x559 c_u_x3329_ 1
     x559 c_u_x3330_ 1
     x560 c_e_x2504_ -1
     x560 c_u_x2576_ -1
     x560 c_u_x3297_ 1
     x560 c_u_x3312_ 1
     x560 c_u_x3313_ 1
     x560 c_u_x3317_ 1
     x560 c_u_x3318_ 1
     x560 c_u_x3322_ 1
     x560 c_u_x3323_ 1
     x560 c_u_x3324_ 1
     x560 c_u_x3327_ 1
     x560 c_u_x3328_ 1
     x560 c_u_x3329_ 1
     x560 c_u_x3330_ 1
     x561 c_e_x2504_ -1
     x561 c_u_x2593_ -1
     x561 c_u_x3298_ 1
     x561 c_u_x3315_ 1
     x561 c_u_x3316_ 1
     x561 c_u_x3320_ 1
     x561 c_u_x3321_ 1
     x561 c_u_x3325_ 1
     x561 c_u_x3326_ 1
     x561 c_u_x3329_ 1
     x561 c_u_x3330_ 1
     x562 c_e_x2504_ -1
     x562 c_u_x2594_ -1
     x562 c_u_x3299_ 1
     x562 c_u_x3316_ 1
     x562 c_u_x3321_ 1
     x562 c_u_x3326_ 1
     x562 c_u_x3330_ 1
     x563 c_e_x2504_ -1
     x563 c_u_x2595_ -1
     x563 c_u_x3300_ 1
     x563 c_u_x3327_ 1
     x564 c_e_x2504_ -1
     x564 c_u_x2596_ -1
     x564 c_u_x3301_ 1
     x564 c_u_x3312_ 1
     x564 c_u_x3317_ 1
     x564 c_u_x3322_ 1
     x564 c_u_x3327_ 1
     x564 c_u_x3328_ 1
     x565 c_e_x2504_ -1
     x565 c_u_x2597_ -1
     x565 c_u_x3302_ 1
     x565 c_u_x3312_ 1
     x565 c_u_x3313_ 1
     x565 c_u_x3317_ 1
     x565 c_u_x3318_ 1
     x565 c_u_x3322_ 1
     x565 c_u_x3323_ 1
     x565 c_u_x3327_ 1
     x565 c_u_x3328_ 1
     x565 c_u_x3329_ 1
     x566 c_e_x2504_ -1
     x566 c_u_x2598_ -1
     x566 c_u_x3303_ 1
     x566 c_u_x3312_ 1
     x566 c_u_x3313_ 1
     x566 c_u_x3314_ 1
     x566 c_u_x3317_ 1
     x566 c_u_x3318_ 1
     x566 c_u_x3319_ 1
     x566 c_u_x3322_ 1
     x566 c_u_x3323_ 1
     x566 c_u_x3324_ 1
     x566 c_u_x3327_ 1
     x566 c_u_x3328_ 1
     x566 c_u_x3329_ 1
     x566 c_u_x3330_ 1
     x566 c_u_x3351_ 1
     x566 c_u_x3352_ 1
     x566 c_u_x3353_ 1
     x567 c_e_x2504_ -1
     x567 c_u_x2614_ -1
     x567 c_u_x3304_ 1
     x567 c_u_x3314_ 1
     x567 c_u_x3315_ 1
     x567 c_u_x3316_ 1
     x567 c_u_x3320_ 1
     x567 c_u_x3321_ 1
     x567 c_u_x3325_ 1
     x567 c_u_x3326_ 1
     x567 c_u_x3330_ 1
     x568 c_e_x2504_ -1
     x568 c_u_x2615_ -1
     x568 c_u_x3305_ 1
     x568 c_u_x3315_ 1
     x568 c_u_x3316_ 1
     x568 c_u_x3321_ 1
     x568 c_u_x3326_ 1
     x569 c_e_x2504_ -1
     x569 c_u_x2616_ -1
     x569 c_u_x3306_ 1
     x569 c_u_x3312_ 1
     x569 c_u_x3316_ 1
     x570 c_e_x2504_ -1
     x570 c_u_x2617_ -1
     x570 c_u_x3307_ 1
     x570 c_u_x3312_ 1
     x570 c_u_x3313_ 1
     x570 c_u_x3317_ 1
     x570 c_u_x3322_ 1
     x570 c_u_x3327_ 1
     x571 c_e_x2504_ -1
     x571 c_u_x2618_ -1
     x571 c_u_x3308_ 1
     x571 c_u_x3312_ 1
     x571 c_u_x3313_ 1
     x571 c_u_x3314_ 1
     x571 c_u_x3317_ 1
     x571 c_u_x3318_ 1
     x571 c_u_x3322_ 1
     x571 c_u_x3323_ 1
     x571 c_u_x3327_ 1
     x571 c_u_x3328_ 1
     x572 c_e_x2504_ -1
     x572 c_u_x2638_ -1
     x572 c_u_x2761_ -1
     x572 c_u_x3309_ 1
     x572 c_u_x3312_ 1
     x572 c_u_x3313_ 1
     x572 c_u_x3314_ 1
     x572 c_u_x3315_ 1
     x572 c_u_x3316_ 1
     x572 c_u_x3320_ 1
     x572 c_u_x3321_ 1
     x572 c_u_x3326_ 1
     x573 c_e_x2504_ -1
     x573 c_u_x2639_ -1
     x573 c_u_x2761_ -1
     x573 c_u_x3310_ 1
     x573 c_u_x3312_ 1
     x573 c_u_x3313_ 1
     x573 c_u_x3314_ 1
     x573 c_u_x3315_ 1
     x573 c_u_x3316_ 1
     x573 c_u_x3317_ 1
     x573 c_u_x3321_ 1
     x574 c_e_x2504_ -1
     x574 c_u_x2640_ -1
     x574 c_u_x3311_ 1
     x574 c_u_x3312_ 1
     x574 c_u_x3313_ 1
     x574 c_u_x3314_ 1
     x574 c_u_x3315_ 1
     x574 c_u_x3316_ 1
     x574 c_u_x3317_ 1
     x574 c_u_x3318_ 1
     x574 c_u_x3322_ 1
     x574 c_u_x3327_ 1
     x575 c_e_x2505_ -1
     x575 c_u_x2572_ -1
     x575 c_u_x3312_ 1
     x575 c_u_x3336_ 1
     x575 c_u_x3341_ 1
     x575 c_u_x3345_ 1
     x575 c_u_x3346_ 1
     x575 c_u_x3347_ 1
     x575 c_u_x3348_ 1
     x575 c_u_x3349_ 1
     x575 c_u_x3350_ 1
     x576 c_e_x2505_ -1
     x576 c_u_x2573_ -1
     x576 c_u_x3313_ 1
     x576 c_u_x3342_ 1
     x576 c_u_x3346_ 1
     x576 c_u_x3347_ 1
     x576 c_u_x3348_ 1
     x576 c_u_x3349_ 1
     x576 c_u_x3350_ 1
     x577 c_e_x2505_ -1
     x577 c_u_x2574_ -1
     x577 c_u_x3314_ 1
     x577 c_u_x3332_ 1
     x577 c_u_x3337_ 1
     x577 c_u_x3342_ 1
     x577 c_u_x3343_ 1
     x577 c_u_x3347_ 1
     x577 c_u_x3348_ 1
     x577 c_u_x3349_ 1
     x577 c_u_x3350_ 1
     x578 c_e_x2505_ -1
     x578 c_u_x2575_ -1
     x578 c_u_x3315_ 1
     x578 c_u_x3332_ 1
     x578 c_u_x3333_ 1
     x578 c_u_x3337_ 1
     x578 c_u_x3338_ 1
     x578 c_u_x3342_ 1
     x578 c_u_x3343_ 1
     x578 c_u_x3344_ 1
     x578 c_u_x3347_ 1
     x578 c_u_x3348_ 1
     x578 c_u_x3349_ 1
     x578 c_u_x3350_ 1
     x579 c_e_x2505_ -1
     x579 c_u_x2576_ -1
     x579 c_u_x3316_ 1
     x579 c_u_x3332_ 1
     x579 c_u_x3333_ 1
     x579 c_u_x3334_ 1
     x579 c_u_x3337_ 1
     x579 c_u_x3338_ 1
     x579 c_u_x3339_ 1
     x579 c_u_x3342_ 1
     x579 c_u_x3343_ 1
     x579 c_u_x3344_ 1
     x579 c_u_x3345_ 1
     x579 c_u_x3347_ 1
     x579 c_u_x3348_ 1
     x579 c_u_x3349_ 1
     x579 c_u_x3350_ 1
     x579 c_u_x3376_ 1
     x579 c_u_x3377_ 1
     x579 c_u_x3378_ 1
     x579 c_u_x3379_ 1
     x580 c_e_x2505_ -1
     x580 c_u_x2593_ -1
     x580 c_u_x3317_ 1
     x580 c_u_x3336_ 1
     x580 c_u_x3341_ 1
     x580 c_u_x3346_ 1
     x580 c_u_x3349_ 1
     x580 c_u_x3350_ 1
     x581 c_e_x2505_ -1
     x581 c_u_x2594_ -1
     x581 c_u_x3318_ 1
     x581 c_u_x3350_ 1
     x582 c_e_x2505_ -1
     x582 c_u_x2595_ -1
     x582 c_u_x3319_ 1
     x582 c_u_x3332_ 1
     x582 c_u_x3337_ 1
     x582 c_u_x3342_ 1
     x582 c_u_x3347_ 1
     x583 c_e_x2505_ -1
     x583 c_u_x2596_ -1
     x583 c_u_x3320_ 1
     x583 c_u_x3332_ 1
     x583 c_u_x3333_ 1
     x583 c_u_x3337_ 1
     x583 c_u_x3338_ 1
     x583 c_u_x3342_ 1
     x583 c_u_x3343_ 1
     x583 c_u_x3347_ 1
     x583 c_u_x3348_ 1
     x584 c_e_x2505_ -1
     x584 c_u_x2597_ -1
     x584 c_u_x3321_ 1
     x584 c_u_x3332_ 1
     x584 c_u_x3333_ 1
     x584 c_u_x3334_ 1
     x584 c_u_x3337_ 1
     x584 c_u_x3338_ 1
     x584 c_u_x3339_ 1
     x584 c_u_x3342_ 1
     x584 c_u_x3343_ 1
     x584 c_u_x3344_ 1
     x584 c_u_x3347_ 1
     x584 c_u_x3348_ 1
     x584 c_u_x3349_ 1
     x584 c_u_x3376_ 1
     x584 c_u_x3377_ 1
     x585 c_e_x2505_ -1
     x585 c_u_x2614_ -1
     x585 c_u_x3322_ 1
     x585 c_u_x3335_ 1
     x585 c_u_x3336_ 1
     x585 c_u_x3341_ 1
     x585 c_u_x3346_ 1
     x585 c_u_x3350_ 1
     x586 c_e_x2505_ -1
     x586 c_u_x2615_ -1
     x586 c_u_x3323_ 1
     x586 c_u_x3332_ 1
     x586 c_u_x3336_ 1
     x587 c_e_x2505_ -1
     x587 c_u_x2616_ -1
     x587 c_u_x3324_ 1
     x587 c_u_x3332_ 1
     x587 c_u_x3333_ 1
     x587 c_u_x3337_ 1
     x587 c_u_x3342_ 1
     x588 c_e_x2505_ -1
     x588 c_u_x2617_ -1
     x588 c_u_x3325_ 1
     x588 c_u_x3332_ 1
     x588 c_u_x3333_ 1
     x588 c_u_x3334_ 1
     x588 c_u_x3337_ 1
     x588 c_u_x3338_ 1
     x588 c_u_x3342_ 1
     x588 c_u_x3343_ 1
     x588 c_u_x3347_ 1
     x589 c_e_x2505_ -1
     x589 c_u_x2618_ -1
     x589 c_u_x3326_ 1
     x589 c_u_x3332_ 1
     x589 c_u_x3333_ 1
     x589 c_u_x3334_ 1
     x589 c_u_x3335_ 1
     x589 c_u_x3337_ 1
     x589 c_u_x3338_ 1
     x589 c_u_x3339_ 1
     x589 c_u_x3342_ 1
     x589 c_u_x3343_ 1
     x589 c_u_x3344_ 1
     x589 c_u_x3347_ 1
     x589 c_u_x3348_ 1
     x589 c_u_x3376_ 1
     x589 c_u_x3377_ 1
     x590 c_e_x2505_ -1
     x590 c_u_x2637_ -1
     x590 c_u_x3327_ 1
     x590 c_u_x3331_ 1
     x590 c_u_x3332_ 1
     x590 c_u_x3333_ 1
     x590 c_u_x3334_ 1
     x590 c_u_x3335_ 1
     x590 c_u_x3336_ 1
     x590 c_u_x3340_ 1
     x590 c_u_x3341_ 1
     x590 c_u_x3346_ 1
     x590 c_u_x3350_ 1
     x591 c_e_x2505_ -1
     x591 c_u_x2638_ -1
     x591 c_u_x2761_ -1
     x591 c_u_x3328_ 1
     x591 c_u_x3332_ 1
     x591 c_u_x3333_ 1
     x591 c_u_x3334_ 1
     x591 c_u_x3335_ 1
     x591 c_u_x3336_ 1
     x591 c_u_x3337_ 1
     x591 c_u_x3341_ 1
     x592 c_e_x2505_ -1
     x592 c_u_x2639_ -1
     x592 c_u_x2761_ -1
     x592 c_u_x3329_ 1
     x592 c_u_x3332_ 1
     x592 c_u_x3333_ 1
     x592 c_u_x3334_ 1
     x592 c_u_x3335_ 1
     x592 c_u_x3336_ 1
     x592 c_u_x3337_ 1
     x592 c_u_x3338_ 1
     x592 c_u_x3342_ 1
     x593 c_e_x2505_ -1
     x593 c_u_x2640_ -1
     x593 c_u_x3330_ 1
     x593 c_u_x3332_ 1
     x593 c_u_x3333_ 1
     x593 c_u_x3334_ 1
     x593 c_u_x3335_ 1
     x593 c_u_x3336_ 1
     x593 c_u_x3337_ 1
     x593 c_u_x3338_ 1
     x593 c_u_x3339_ 1
     x593 c_u_x3342_ 1
     x593 c_u_x3343_ 1
     x593 c_u_x3347_ 1
     x594 c_e_x2506_ -1
     x594 c_u_x2571_ -1
     x594 c_u_x3332_ 1
     x594 c_u_x3351_ 1
     x594 c_u_x3357_ 1
     x594 c_u_x3362_ 1
     x594 c_u_x3363_ 1
     x594 c_u_x3367_ 1
     x594 c_u_x3368_ 1
     x594 c_u_x3369_ 1
     x594 c_u_x3370_ 1
     x594 c_u_x3371_ 1
     x594 c_u_x3372_ 1
     x594 c_u_x3373_ 1
     x594 c_u_x3374_ 1
     x594 c_u_x3375_ 1
     x595 c_e_x2506_ -1
     x595 c_u_x2572_ -1
     x595 c_u_x3333_ 1
     x595 c_u_x3363_ 1
     x595 c_u_x3364_ 1
     x595 c_u_x3368_ 1
     x595 c_u_x3369_ 1
     x595 c_u_x3370_ 1
     x595 c_u_x3371_ 1
     x595 c_u_x3372_ 1
     x595 c_u_x3373_ 1
     x595 c_u_x3374_ 1
     x595 c_u_x3375_ 1
     x596 c_e_x2506_ -1
     x596 c_u_x2573_ -1
     x596 c_u_x3334_ 1
     x596 c_u_x3358_ 1
     x596 c_u_x3364_ 1
     x596 c_u_x3365_ 1
     x596 c_u_x3369_ 1
     x596 c_u_x3370_ 1
     x596 c_u_x3371_ 1
     x596 c_u_x3372_ 1
     x596 c_u_x3373_ 1
     x596 c_u_x3374_ 1
     x596 c_u_x3375_ 1
     x597 c_e_x2506_ -1
     x597 c_u_x2574_ -1
     x597 c_u_x3335_ 1
     x597 c_u_x3354_ 1
     x597 c_u_x3358_ 1
     x597 c_u_x3359_ 1
     x597 c_u_x3364_ 1
     x597 c_u_x3365_ 1
     x597 c_u_x3366_ 1
     x597 c_u_x3370_ 1
     x597 c_u_x3371_ 1
     x597 c_u_x3372_ 1
     x597 c_u_x3373_ 1
     x597 c_u_x3374_ 1
     x597 c_u_x3375_ 1
     x598 c_e_x2506_ -1
     x598 c_u_x2575_ -1
     x598 c_u_x3336_ 1
     x598 c_u_x3354_ 1
     x598 c_u_x3355_ 1
     x598 c_u_x3358_ 1
     x598 c_u_x3359_ 1
     x598 c_u_x3360_ 1
     x598 c_u_x3364_ 1
     x598 c_u_x3365_ 1
     x598 c_u_x3366_ 1
     x598 c_u_x3367_ 1
     x598 c_u_x3370_ 1
     x598 c_u_x3371_ 1
     x598 c_u_x3372_ 1
     x598 c_u_x3373_ 1
     x598 c_u_x3374_ 1
     x598 c_u_x3375_ 1
     x598 c_u_x3401_ 1
     x598 c_u_x3402_ 1
     x599 c_e_x2506_ -1
     x599 c_u_x2592_ -1
     x599 c_u_x3337_ 1
     x599 c_u_x3352_ 1
     x599 c_u_x3357_ 1
     x599 c_u_x3362_ 1
     x599 c_u_x3363_ 1
     x599 c_u_x3368_ 1
     x599 c_u_x3369_ 1
     x599 c_u_x3372_ 1
     x599 c_u_x3373_ 1
     x599 c_u_x3374_ 1
     x599 c_u_x3375_ 1
     x600 c_e_x2506_ -1
     x600 c_u_x2593_ -1
     x600 c_u_x3338_ 1
     x600 c_u_x3363_ 1
     x600 c_u_x3369_ 1
     x600 c_u_x3373_ 1
     x600 c_u_x3374_ 1
     x600 c_u_x3375_ 1
     x601 c_e_x2506_ -1
     x601 c_u_x2594_ -1
     x601 c_u_x3339_ 1
     x601 c_u_x3358_ 1
     x601 c_u_x3364_ 1
     x601 c_u_x3370_ 1
     x601 c_u_x3374_ 1
     x601 c_u_x3375_ 1
     x602 c_e_x2506_ -1
     x602 c_u_x2595_ -1
     x602 c_u_x3340_ 1
     x602 c_u_x3354_ 1
     x602 c_u_x3358_ 1
     x602 c_u_x3359_ 1
     x602 c_u_x3364_ 1
     x602 c_u_x3365_ 1
     x602 c_u_x3370_ 1
     x602 c_u_x3371_ 1
     x602 c_u_x3374_ 1
     x602 c_u_x3375_ 1
     x603 c_e_x2506_ -1
     x603 c_u_x2596_ -1
     x603 c_u_x3341_ 1
     x603 c_u_x3354_ 1
     x603 c_u_x3355_ 1
     x603 c_u_x3358_ 1
     x603 c_u_x3359_ 1
     x603 c_u_x3360_ 1
     x603 c_u_x3364_ 1
     x603 c_u_x3365_ 1
     x603 c_u_x3366_ 1
     x603 c_u_x3370_ 1
     x603 c_u_x3371_ 1
     x603 c_u_x3372_ 1
     x603 c_u_x3374_ 1
     x603 c_u_x3375_ 1
     x604 c_e_x2506_ -1
     x604 c_u_x2613_ -1
     x604 c_u_x2770_ -1
     x604 c_u_x3342_ 1
     x604 c_u_x3353_ 1
     x604 c_u_x3356_ 1
     x604 c_u_x3357_ 1
     x604 c_u_x3362_ 1
     x604 c_u_x3363_ 1
     x604 c_u_x3368_ 1
     x604 c_u_x3369_ 1
     x604 c_u_x3373_ 1
     x604 c_u_x3375_ 1
     x605 c_e_x2506_ -1
     x605 c_u_x2614_ -1
     x605 c_u_x3343_ 1
     x605 c_u_x3357_ 1
     x605 c_u_x3363_ 1
     x605 c_u_x3369_ 1
     x606 c_e_x2506_ -1
     x606 c_u_x2615_ -1
     x606 c_u_x3344_ 1
     x606 c_u_x3354_ 1
     x606 c_u_x3358_ 1
     x606 c_u_x3364_ 1
     x607 c_e_x2506_ -1
     x607 c_u_x2616_ -1
     x607 c_u_x3345_ 1
     x607 c_u_x3354_ 1
     x607 c_u_x3355_ 1
     x607 c_u_x3358_ 1
     x607 c_u_x3359_ 1
     x607 c_u_x3364_ 1
     x607 c_u_x3365_ 1
     x607 c_u_x3370_ 1
     x607 c_u_x3374_ 1
     x608 c_e_x2506_ -1
     x608 c_u_x2617_ -1
     x608 c_u_x3346_ 1
     x608 c_u_x3354_ 1
     x608 c_u_x3355_ 1
     x608 c_u_x3356_ 1
     x608 c_u_x3358_ 1
     x608 c_u_x3359_ 1
     x608 c_u_x3360_ 1
     x608 c_u_x3364_ 1
     x608 c_u_x3365_ 1
     x608 c_u_x3366_ 1
     x608 c_u_x3370_ 1
     x608 c_u_x3371_ 1
     x608 c_u_x3374_ 1
     x608 c_u_x3375_ 1
     x609 c_e_x2506_ -1
     x609 c_u_x2637_ -1
     x609 c_u_x3347_ 1
     x609 c_u_x3354_ 1
     x609 c_u_x3355_ 1
     x609 c_u_x3356_ 1
     x609 c_u_x3357_ 1
     x609 c_u_x3358_ 1
     x609 c_u_x3362_ 1
     x609 c_u_x3363_ 1
     x609 c_u_x3369_ 1
     x610 c_e_x2506_ -1
     x610 c_u_x2638_ -1
     x610 c_u_x2761_ -1
     x610 c_u_x3348_ 1
     x610 c_u_x3354_ 1
     x610 c_u_x3355_ 1
     x610 c_u_x3356_ 1
     x610 c_u_x3357_ 1
     x610 c_u_x3358_ 1
     x610 c_u_x3359_ 1
     x610 c_u_x3363_ 1
     x610 c_u_x3364_ 1
     x611 c_e_x2506_ -1
     x611 c_u_x2639_ -1
     x611 c_u_x2761_ -1
     x611 c_u_x3349_ 1
     x611 c_u_x3354_ 1
     x611 c_u_x3355_ 1
     x611 c_u_x3356_ 1
     x611 c_u_x3357_ 1
     x611 c_u_x3358_ 1
     x611 c_u_x3359_ 1
     x611 c_u_x3360_ 1
     x611 c_u_x3364_ 1
     x611 c_u_x3365_ 1
     x611 c_u_x3370_ 1
     x612 c_e_x2506_ -1
     x612 c_u_x2640_ -1
     x612 c_u_x3350_ 1
     x612 c_u_x3354_ 1
     x612 c_u_x3355_ 1
     x612 c_u_x3356_ 1
     x612 c_u_x3357_ 1
     x612 c_u_x3358_ 1
     x612 c_u_x3359_ 1
     x612 c_u_x3360_ 1
     x612 c_u_x3361_ 1
     x612 c_u_x3364_ 1
     x612 c_u_x3365_ 1
     x612 c_u_x3366_ 1
     x612 c_u_x3370_ 1
     x612 c_u_x3371_ 1
     x612 c_u_x3374_ 1
     x613 c_e_x2507_ -1
     x613 c_u_x2571_ -1
     x613 c_u_x3354_ 1
     x613 c_u_x3387_ 1
     x613 c_u_x3391_ 1
     x613 c_u_x3392_ 1
     x613 c_u_x3393_ 1
     x613 c_u_x3394_ 1
     x613 c_u_x3395_ 1
     x613 c_u_x3396_ 1
     x613 c_u_x3397_ 1
     x613 c_u_x3398_ 1
     x613 c_u_x3399_ 1
     x613 c_u_x3400_ 1
     x614 c_e_x2507_ -1
     x614 c_u_x2572_ -1
     x614 c_u_x3355_ 1
     x614 c_u_x3388_ 1
     x614 c_u_x3392_ 1
     x614 c_u_x3393_ 1
     x614 c_u_x3394_ 1
     x614 c_u_x3395_ 1
     x614 c_u_x3396_ 1
     x614 c_u_x3397_ 1
     x614 c_u_x3398_ 1
     x614 c_u_x3399_ 1
     x614 c_u_x3400_ 1
     x615 c_e_x2507_ -1
     x615 c_u_x2573_ -1
     x615 c_u_x3356_ 1
     x615 c_u_x3383_ 1
     x615 c_u_x3388_ 1
     x615 c_u_x3389_ 1
     x615 c_u_x3393_ 1
     x615 c_u_x3394_ 1
     x615 c_u_x3395_ 1
     x615 c_u_x3396_ 1
     x615 c_u_x3397_ 1
     x615 c_u_x3398_ 1
     x615 c_u_x3399_ 1
     x615 c_u_x3400_ 1
     x616 c_e_x2507_ -1
     x616 c_u_x2574_ -1
     x616 c_u_x3357_ 1
     x616 c_u_x3380_ 1
     x616 c_u_x3383_ 1
     x616 c_u_x3384_ 1
     x616 c_u_x3388_ 1
     x616 c_u_x3389_ 1
     x616 c_u_x3390_ 1
     x616 c_u_x3393_ 1
     x616 c_u_x3394_ 1
     x616 c_u_x3395_ 1
     x616 c_u_x3396_ 1
     x616 c_u_x3397_ 1
     x616 c_u_x3398_ 1
     x616 c_u_x3399_ 1
     x616 c_u_x3400_ 1
     x616 c_u_x3425_ 1
     x616 c_u_x3426_ 1
     x616 c_u_x3680_ 1
     x616 c_u_x3681_ 1
     x616 c_u_x3682_ 1
     x617 c_e_x2507_ -1
     x617 c_u_x2591_ -1
     x617 c_u_x3358_ 1
     x617 c_u_x3376_ 1
     x617 c_u_x3382_ 1
     x617 c_u_x3386_ 1
     x617 c_u_x3387_ 1
     x617 c_u_x3391_ 1
     x617 c_u_x3392_ 1
     x617 c_u_x3395_ 1
     x617 c_u_x3396_ 1
     x617 c_u_x3397_ 1
     x617 c_u_x3398_ 1
     x617 c_u_x3399_ 1
     x617 c_u_x3400_ 1
     x618 c_e_x2507_ -1
     x618 c_u_x2592_ -1
     x618 c_u_x3359_ 1
     x618 c_u_x3387_ 1
     x618 c_u_x3392_ 1
     x618 c_u_x3396_ 1
     x618 c_u_x3397_ 1
     x618 c_u_x3398_ 1
     x618 c_u_x3399_ 1
     x618 c_u_x3400_ 1
     x619 c_e_x2507_ -1
     x619 c_u_x2593_ -1
     x619 c_u_x3360_ 1
     x619 c_u_x3393_ 1
     x619 c_u_x3397_ 1
     x619 c_u_x3398_ 1
     x619 c_u_x3399_ 1
     x619 c_u_x3400_ 1
     x620 c_e_x2507_ -1
     x620 c_u_x2594_ -1
     x620 c_u_x3361_ 1
     x620 c_u_x3383_ 1
     x620 c_u_x3388_ 1
     x620 c_u_x3393_ 1
     x620 c_u_x3394_ 1
     x620 c_u_x3398_ 1
     x620 c_u_x3399_ 1
     x620 c_u_x3400_ 1
     x621 c_e_x2507_ -1
     x621 c_u_x2595_ -1
     x621 c_u_x3362_ 1
     x621 c_u_x3380_ 1
     x621 c_u_x3383_ 1
     x621 c_u_x3384_ 1
     x621 c_u_x3388_ 1
     x621 c_u_x3389_ 1
     x621 c_u_x3393_ 1
     x621 c_u_x3394_ 1
     x621 c_u_x3395_ 1
     x621 c_u_x3398_ 1
     x621 c_u_x3399_ 1
     x621 c_u_x3400_ 1
     x622 c_e_x2507_ -1
     x622 c_u_x2596_ -1
     x622 c_u_x3363_ 1
     x622 c_u_x3380_ 1
     x622 c_u_x3381_ 1
     x622 c_u_x3383_ 1
     x622 c_u_x3384_ 1
     x622 c_u_x3385_ 1
     x622 c_u_x3388_ 1
     x622 c_u_x3389_ 1
     x622 c_u_x3390_ 1
     x622 c_u_x3393_ 1
     x622 c_u_x3394_ 1
     x622 c_u_x3395_ 1
     x622 c_u_x3396_ 1
     x622 c_u_x3398_ 1
     x622 c_u_x3399_ 1
     x622 c_u_x3400_ 1
     x622 c_u_x3424_ 1
     x622 c_u_x3425_ 1
     x622 c_u_x3426_ 1
     x622 c_u_x3679_ 1
     x622 c_u_x3680_ 1
     x622 c_u_x3681_ 1
     x622 c_u_x3682_ 1
     x623 c_e_x2507_ -1
     x623 c_u_x2612_ -1
     x623 c_u_x3364_ 1
     x623 c_u_x3377_ 1
     x623 c_u_x3381_ 1
     x623 c_u_x3382_ 1
     x623 c_u_x3386_ 1
     x623 c_u_x3387_ 1
     x623 c_u_x3391_ 1
     x623 c_u_x3392_ 1
     x623 c_u_x3396_ 1
     x623 c_u_x3397_ 1
     x623 c_u_x3399_ 1
     x623 c_u_x3400_ 1
     x624 c_e_x2507_ -1
     x624 c_u_x2613_ -1
     x624 c_u_x2770_ -1
     x624 c_u_x3365_ 1
     x624 c_u_x3382_ 1
     x624 c_u_x3387_ 1
     x624 c_u_x3392_ 1
     x624 c_u_x3397_ 1
     x624 c_u_x3400_ 1
     x625 c_e_x2507_ -1
     x625 c_u_x2614_ -1
     x625 c_u_x3366_ 1
     x626 c_e_x2507_ -1
     x626 c_u_x2615_ -1
     x626 c_u_x3367_ 1
     x626 c_u_x3380_ 1
     x626 c_u_x3383_ 1
     x626 c_u_x3388_ 1
     x626 c_u_x3393_ 1
     x626 c_u_x3398_ 1
     x627 c_e_x2507_ -1
     x627 c_u_x2616_ -1
     x627 c_u_x3368_ 1
     x627 c_u_x3380_ 1
     x627 c_u_x3381_ 1
     x627 c_u_x3383_ 1
     x627 c_u_x3384_ 1
     x627 c_u_x3388_ 1
     x627 c_u_x3389_ 1
     x627 c_u_x3393_ 1
     x627 c_u_x3394_ 1
     x627 c_u_x3398_ 1
     x627 c_u_x3399_ 1
     x628 c_e_x2507_ -1
     x628 c_u_x2617_ -1
     x628 c_u_x3369_ 1
     x628 c_u_x3380_ 1
     x628 c_u_x3381_ 1
     x628 c_u_x3382_ 1
     x628 c_u_x3383_ 1
     x628 c_u_x3384_ 1
     x628 c_u_x3385_ 1
     x628 c_u_x3388_ 1
     x628 c_u_x3389_ 1
     x628 c_u_x3390_ 1
     x628 c_u_x3393_ 1
     x628 c_u_x3394_ 1
     x628 c_u_x3395_ 1
     x628 c_u_x3398_ 1
     x628 c_u_x3399_ 1
     x628 c_u_x3400_ 1
     x628 c_u_x3424_ 1
     x628 c_u_x3425_ 1
     x628 c_u_x3679_ 1
     x628 c_u_x3680_ 1
     x629 c_e_x2507_ -1
     x629 c_u_x2636_ -1
     x629 c_u_x2770_ -1
     x629 c_u_x3370_ 1
     x629 c_u_x3378_ 1
     x629 c_u_x3380_ 1
     x629 c_u_x3381_ 1
     x629 c_u_x3382_ 1
     x629 c_u_x3386_ 1
     x629 c_u_x3387_ 1
     x629 c_u_x3392_ 1
     x629 c_u_x3397_ 1
     x630 c_e_x2507_ -1
     x630 c_u_x2637_ -1
     x630 c_u_x3371_ 1
     x630 c_u_x3380_ 1
     x630 c_u_x3381_ 1
     x630 c_u_x3382_ 1
     x630 c_u_x3383_ 1
     x630 c_u_x3387_ 1
     x631 c_e_x2507_ -1
     x631 c_u_x2638_ -1
     x631 c_u_x2761_ -1
     x631 c_u_x3372_ 1
     x631 c_u_x3380_ 1
     x631 c_u_x3381_ 1
     x631 c_u_x3382_ 1
     x631 c_u_x3383_ 1
     x631 c_u_x3384_ 1
     x631 c_u_x3388_ 1
     x631 c_u_x3393_ 1
     x632 c_e_x2507_ -1
     x632 c_u_x2639_ -1
     x632 c_u_x2761_ -1
     x632 c_u_x3373_ 1
     x632 c_u_x3380_ 1
     x632 c_u_x3381_ 1
     x632 c_u_x3382_ 1
     x632 c_u_x3383_ 1
     x632 c_u_x3384_ 1
     x632 c_u_x3385_ 1
     x632 c_u_x3388_ 1
     x632 c_u_x3389_ 1
     x632 c_u_x3393_ 1
     x632 c_u_x3394_ 1
     x632 c_u_x3398_ 1
     x633 c_e_x2507_ -1
     x633 c_u_x2653_ -1
     x633 c_u_x3374_ 1
     x633 c_u_x3379_ 1
     x633 c_u_x3380_ 1
     x633 c_u_x3381_ 1
     x633 c_u_x3382_ 1
     x633 c_u_x3383_ 1
     x633 c_u_x3384_ 1
     x633 c_u_x3385_ 1
     x633 c_u_x3386_ 1
     x633 c_u_x3387_ 1
     x633 c_u_x3388_ 1
     x633 c_u_x3392_ 1
     x634 c_e_x2507_ -1
     x634 c_u_x2654_ -1
     x634 c_u_x3375_ 1
     x634 c_u_x3380_ 1
     x634 c_u_x3381_ 1
     x634 c_u_x3382_ 1
     x634 c_u_x3383_ 1
     x634 c_u_x3384_ 1
     x634 c_u_x3385_ 1
     x634 c_u_x3386_ 1
     x634 c_u_x3387_ 1
     x634 c_u_x3388_ 1
     x634 c_u_x3389_ 1
     x634 c_u_x3393_ 1
     x635 c_e_x2508_ -1
     x635 c_u_x2571_ -1
     x635 c_u_x3380_ 1
     x635 c_u_x3410_ 1
     x635 c_u_x3413_ 1
     x635 c_u_x3414_ 1
     x635 c_u_x3415_ 1
     x635 c_u_x3416_ 1
     x635 c_u_x3417_ 1
     x635 c_u_x3418_ 1
     x635 c_u_x3419_ 1
     x635 c_u_x3420_ 1
     x635 c_u_x3421_ 1
     x635 c_u_x3422_ 1
     x635 c_u_x3423_ 1
     x635 c_u_x3662_ 1
     x635 c_u_x3665_ 1
     x635 c_u_x3666_ 1
     x635 c_u_x3667_ 1
     x635 c_u_x3668_ 1
     x635 c_u_x3669_ 1
     x635 c_u_x3670_ 1
     x635 c_u_x3671_ 1
     x635 c_u_x3672_ 1
     x635 c_u_x3673_ 1
     x635 c_u_x3674_ 1
     x635 c_u_x3675_ 1
     x635 c_u_x3676_ 1
     x635 c_u_x3677_ 1
     x635 c_u_x3678_ 1
     x636 c_e_x2508_ -1
     x636 c_u_x2572_ -1
     x636 c_u_x3381_ 1
     x636 c_u_x3410_ 1
     x636 c_u_x3411_ 1
     x636 c_u_x3414_ 1
     x636 c_u_x3415_ 1
     x636 c_u_x3416_ 1
     x636 c_u_x3417_ 1
     x636 c_u_x3418_ 1
     x636 c_u_x3419_ 1
     x636 c_u_x3420_ 1
     x636 c_u_x3421_ 1
     x636 c_u_x3422_ 1
     x636 c_u_x3423_ 1
     x636 c_u_x3662_ 1
     x636 c_u_x3663_ 1
     x636 c_u_x3666_ 1
     x636 c_u_x3667_ 1
     x636 c_u_x3668_ 1
     x636 c_u_x3669_ 1
     x636 c_u_x3670_ 1
     x636 c_u_x3671_ 1
     x636 c_u_x3672_ 1
     x636 c_u_x3673_ 1
     x636 c_u_x3674_ 1
     x636 c_u_x3675_ 1
     x636 c_u_x3676_ 1
     x636 c_u_x3677_ 1
     x636 c_u_x3678_ 1
     x637 c_e_x2508_ -1
     x637 c_u_x2573_ -1
     x637 c_u_x3382_ 1
     x637 c_u_x3403_ 1
     x637 c_u_x3406_ 1
     x637 c_u_x3410_ 1
     x637 c_u_x3411_ 1
     x637 c_u_x3412_ 1
     x637 c_u_x3415_ 1
     x637 c_u_x3416_ 1
     x637 c_u_x3417_ 1
     x637 c_u_x3418_ 1
     x637 c_u_x3419_ 1
     x637 c_u_x3420_ 1
     x637 c_u_x3421_ 1
     x637 c_u_x3422_ 1
     x637 c_u_x3423_ 1
     x637 c_u_x3658_ 1
     x637 c_u_x3662_ 1
     x637 c_u_x3663_ 1
     x637 c_u_x3664_ 1
     x637 c_u_x3667_ 1
     x637 c_u_x3668_ 1
     x637 c_u_x3669_ 1
     x637 c_u_x3670_ 1
     x637 c_u_x3671_ 1
     x637 c_u_x3672_ 1
     x637 c_u_x3673_ 1
     x637 c_u_x3674_ 1
     x637 c_u_x3675_ 1
     x637 c_u_x3676_ 1
     x637 c_u_x3677_ 1
     x637 c_u_x3678_ 1
     x637 c_u_x3707_ 1
     x637 c_u_x3708_ 1
     x638 c_e_x2508_ -1
     x638 c_u_x2591_ -1
     x638 c_u_x3383_ 1
     x638 c_u_x3409_ 1
     x638 c_u_x3413_ 1
     x638 c_u_x3414_ 1
     x638 c_u_x3418_ 1
     x638 c_u_x3419_ 1
     x638 c_u_x3420_ 1
     x638 c_u_x3421_ 1
     x638 c_u_x3422_ 1
     x638 c_u_x3423_ 1
     x638 c_u_x3661_ 1
     x638 c_u_x3665_ 1
     x638 c_u_x3666_ 1
     x638 c_u_x3670_ 1
     x638 c_u_x3671_ 1
     x638 c_u_x3672_ 1
     x638 c_u_x3673_ 1
     x638 c_u_x3674_ 1
     x638 c_u_x3675_ 1
     x638 c_u_x3676_ 1
     x638 c_u_x3677_ 1
     x638 c_u_x3678_ 1
     x639 c_e_x2508_ -1
     x639 c_u_x2592_ -1
     x639 c_u_x3384_ 1
     x639 c_u_x3414_ 1
     x639 c_u_x3415_ 1
     x639 c_u_x3419_ 1
     x639 c_u_x3420_ 1
     x639 c_u_x3421_ 1
     x639 c_u_x3422_ 1
     x639 c_u_x3423_ 1
     x639 c_u_x3666_ 1
     x639 c_u_x3667_ 1
     x639 c_u_x3671_ 1
     x639 c_u_x3672_ 1
     x639 c_u_x3673_ 1
     x639 c_u_x3674_ 1
     x639 c_u_x3675_ 1
     x639 c_u_x3676_ 1
     x639 c_u_x3677_ 1
     x639 c_u_x3678_ 1
     x640 c_e_x2508_ -1
     x640 c_u_x2593_ -1
     x640 c_u_x3385_ 1
     x640 c_u_x3410_ 1
     x640 c_u_x3415_ 1
     x640 c_u_x3416_ 1
     x640 c_u_x3420_ 1
     x640 c_u_x3421_ 1
     x640 c_u_x3422_ 1
     x640 c_u_x3423_ 1
     x640 c_u_x3662_ 1
     x640 c_u_x3667_ 1
     x640 c_u_x3668_ 1
     x640 c_u_x3672_ 1
     x640 c_u_x3673_ 1
     x640 c_u_x3674_ 1
     x640 c_u_x3675_ 1
     x640 c_u_x3676_ 1
     x640 c_u_x3677_ 1
     x640 c_u_x3678_ 1
     x641 c_e_x2508_ -1
     x641 c_u_x2594_ -1
     x641 c_u_x3386_ 1
     x641 c_u_x3403_ 1
     x641 c_u_x3406_ 1
     x641 c_u_x3410_ 1
     x641 c_u_x3411_ 1
     x641 c_u_x3415_ 1
     x641 c_u_x3416_ 1
     x641 c_u_x3417_ 1
     x641 c_u_x3420_ 1
     x641 c_u_x3421_ 1
     x641 c_u_x3422_ 1
     x641 c_u_x3423_ 1
     x641 c_u_x3658_ 1
     x641 c_u_x3662_ 1
     x641 c_u_x3663_ 1
     x641 c_u_x3667_ 1
     x641 c_u_x3668_ 1
     x641 c_u_x3669_ 1
     x641 c_u_x3673_ 1
     x641 c_u_x3674_ 1
     x641 c_u_x3675_ 1
     x641 c_u_x3676_ 1
     x641 c_u_x3677_ 1
     x641 c_u_x3678_ 1
     x642 c_e_x2508_ -1
     x642 c_u_x2595_ -1
     x642 c_u_x3387_ 1
     x642 c_u_x3403_ 1
     x642 c_u_x3404_ 1
     x642 c_u_x3406_ 1
     x642 c_u_x3407_ 1
     x642 c_u_x3410_ 1
     x642 c_u_x3411_ 1
     x642 c_u_x3412_ 1
     x642 c_u_x3415_ 1
     x642 c_u_x3416_ 1
     x642 c_u_x3417_ 1
     x642 c_u_x3418_ 1
     x642 c_u_x3420_ 1
     x642 c_u_x3421_ 1
     x642 c_u_x3422_ 1
     x642 c_u_x3423_ 1
     x642 c_u_x3656_ 1
     x642 c_u_x3658_ 1
     x642 c_u_x3659_ 1
     x642 c_u_x3662_ 1
     x642 c_u_x3663_ 1
     x642 c_u_x3664_ 1
     x642 c_u_x3667_ 1
     x642 c_u_x3668_ 1
     x642 c_u_x3669_ 1
     x642 c_u_x3670_ 1
     x642 c_u_x3673_ 1
     x642 c_u_x3674_ 1
     x642 c_u_x3675_ 1
     x642 c_u_x3676_ 1
     x642 c_u_x3677_ 1
     x642 c_u_x3678_ 1
     x642 c_u_x3707_ 1
     x642 c_u_x3708_ 1
     x643 c_e_x2508_ -1
     x643 c_u_x2612_ -1
     x643 c_u_x3388_ 1
     x643 c_u_x3405_ 1
     x643 c_u_x3409_ 1
     x643 c_u_x3413_ 1
     x643 c_u_x3414_ 1
     x643 c_u_x3419_ 1
     x643 c_u_x3422_ 1
     x643 c_u_x3423_ 1
     x643 c_u_x3657_ 1
     x643 c_u_x3661_ 1
     x643 c_u_x3665_ 1
     x643 c_u_x3666_ 1
     x643 c_u_x3671_ 1
     x643 c_u_x3672_ 1
     x643 c_u_x3675_ 1
     x643 c_u_x3676_ 1
     x643 c_u_x3677_ 1
     x643 c_u_x3678_ 1
     x644 c_e_x2508_ -1
     x644 c_u_x2613_ -1
     x644 c_u_x2770_ -1
     x644 c_u_x3389_ 1
     x644 c_u_x3414_ 1
     x644 c_u_x3423_ 1
     x644 c_u_x3666_ 1
     x644 c_u_x3672_ 1
     x644 c_u_x3676_ 1
     x644 c_u_x3677_ 1
     x644 c_u_x3678_ 1
     x645 c_e_x2508_ -1
     x645 c_u_x2614_ -1
     x645 c_u_x3390_ 1
     x645 c_u_x3403_ 1
     x645 c_u_x3410_ 1
     x645 c_u_x3415_ 1
     x645 c_u_x3420_ 1
     x645 c_u_x3662_ 1
     x645 c_u_x3667_ 1
     x645 c_u_x3673_ 1
     x645 c_u_x3677_ 1
     x645 c_u_x3678_ 1
     x646 c_e_x2508_ -1
     x646 c_u_x2615_ -1
     x646 c_u_x3391_ 1
     x646 c_u_x3403_ 1
     x646 c_u_x3404_ 1
     x646 c_u_x3406_ 1
     x646 c_u_x3410_ 1
     x646 c_u_x3411_ 1
     x646 c_u_x3415_ 1
     x646 c_u_x3416_ 1
     x646 c_u_x3420_ 1
     x646 c_u_x3421_ 1
     x646 c_u_x3656_ 1
     x646 c_u_x3658_ 1
     x646 c_u_x3662_ 1
     x646 c_u_x3663_ 1
     x646 c_u_x3667_ 1
     x646 c_u_x3668_ 1
     x646 c_u_x3673_ 1
     x646 c_u_x3674_ 1
     x646 c_u_x3677_ 1
     x646 c_u_x3678_ 1
     x647 c_e_x2508_ -1
     x647 c_u_x2616_ -1
     x647 c_u_x3392_ 1
     x647 c_u_x3403_ 1
     x647 c_u_x3404_ 1
     x647 c_u_x3405_ 1
     x647 c_u_x3406_ 1
     x647 c_u_x3407_ 1
     x647 c_u_x3410_ 1
     x647 c_u_x3411_ 1
     x647 c_u_x3412_ 1
     x647 c_u_x3415_ 1
     x647 c_u_x3416_ 1
     x647 c_u_x3417_ 1
     x647 c_u_x3420_ 1
     x647 c_u_x3421_ 1
     x647 c_u_x3422_ 1
     x647 c_u_x3656_ 1
     x647 c_u_x3657_ 1
     x647 c_u_x3658_ 1
     x647 c_u_x3659_ 1
     x647 c_u_x3662_ 1
     x647 c_u_x3663_ 1
     x647 c_u_x3664_ 1
     x647 c_u_x3667_ 1
     x647 c_u_x3668_ 1
     x647 c_u_x3669_ 1
     x647 c_u_x3673_ 1
     x647 c_u_x3674_ 1
     x647 c_u_x3675_ 1
     x647 c_u_x3677_ 1
     x647 c_u_x3678_ 1
     x648 c_e_x2508_ -1
     x648 c_u_x2635_ -1
     x648 c_u_x3393_ 1
     x648 c_u_x3401_ 1
     x648 c_u_x3403_ 1
     x648 c_u_x3404_ 1
     x648 c_u_x3405_ 1
     x648 c_u_x3408_ 1
     x648 c_u_x3409_ 1
     x648 c_u_x3413_ 1
     x648 c_u_x3414_ 1
     x648 c_u_x3419_ 1
     x648 c_u_x3423_ 1
     x648 c_u_x3656_ 1
     x648 c_u_x3657_ 1
     x648 c_u_x3660_ 1
     x648 c_u_x3661_ 1
     x648 c_u_x3665_ 1
     x648 c_u_x3666_ 1
     x648 c_u_x3671_ 1
     x648 c_u_x3672_ 1
     x648 c_u_x3676_ 1
     x648 c_u_x3678_ 1
     x649 c_e_x2508_ -1
     x649 c_u_x2636_ -1
     x649 c_u_x2770_ -1
     x649 c_u_x3394_ 1
     x649 c_u_x3403_ 1
     x649 c_u_x3404_ 1
     x649 c_u_x3405_ 1
     x649 c_u_x3409_ 1
     x649 c_u_x3414_ 1
     x649 c_u_x3656_ 1
     x649 c_u_x3657_ 1
     x649 c_u_x3661_ 1
     x649 c_u_x3666_ 1
     x649 c_u_x3672_ 1
     x650 c_e_x2508_ -1
     x650 c_u_x2637_ -1
     x650 c_u_x3395_ 1
     x650 c_u_x3403_ 1
     x650 c_u_x3404_ 1
     x650 c_u_x3405_ 1
     x650 c_u_x3406_ 1
     x650 c_u_x3410_ 1
     x650 c_u_x3415_ 1
     x650 c_u_x3656_ 1
     x650 c_u_x3657_ 1
     x650 c_u_x3658_ 1
     x650 c_u_x3662_ 1
     x650 c_u_x3667_ 1
     x651 c_e_x2508_ -1
     x651 c_u_x2638_ -1
     x651 c_u_x2761_ -1
     x651 c_u_x3396_ 1
     x651 c_u_x3403_ 1
     x651 c_u_x3404_ 1
     x651 c_u_x3405_ 1
     x651 c_u_x3406_ 1
     x651 c_u_x3407_ 1
     x651 c_u_x3410_ 1
     x651 c_u_x3411_ 1
     x651 c_u_x3415_ 1
     x651 c_u_x3416_ 1
     x651 c_u_x3420_ 1
     x651 c_u_x3656_ 1
     x651 c_u_x3657_ 1
     x651 c_u_x3658_ 1
     x651 c_u_x3659_ 1
     x651 c_u_x3662_ 1
     x651 c_u_x3663_ 1
     x651 c_u_x3667_ 1
     x651 c_u_x3668_ 1
     x651 c_u_x3673_ 1
     x651 c_u_x3677_ 1
     x652 c_e_x2508_ -1
     x652 c_u_x2639_ -1
     x652 c_u_x2761_ -1
     x652 c_u_x3397_ 1
     x652 c_u_x3403_ 1
     x652 c_u_x3404_ 1
     x652 c_u_x3405_ 1
     x652 c_u_x3406_ 1
     x652 c_u_x3407_ 1
     x652 c_u_x3408_ 1
     x652 c_u_x3410_ 1
     x652 c_u_x3411_ 1
     x652 c_u_x3412_ 1
     x652 c_u_x3415_ 1
     x652 c_u_x3416_ 1
     x652 c_u_x3417_ 1
     x652 c_u_x3420_ 1
     x652 c_u_x3421_ 1
     x652 c_u_x3449_ 1
     x652 c_u_x3656_ 1
     x652 c_u_x3657_ 1
     x652 c_u_x3658_ 1
     x652 c_u_x3659_ 1
     x652 c_u_x3660_ 1
     x652 c_u_x3662_ 1
     x652 c_u_x3663_ 1
     x652 c_u_x3664_ 1
     x652 c_u_x3667_ 1
     x652 c_u_x3668_ 1
     x652 c_u_x3669_ 1
     x652 c_u_x3673_ 1
     x652 c_u_x3674_ 1
     x652 c_u_x3677_ 1
     x652 c_u_x3678_ 1
     x653 c_e_x2508_ -1
     x653 c_u_x2652_ -1
     x653 c_u_x3398_ 1
     x653 c_u_x3402_ 1
     x653 c_u_x3403_ 1
     x653 c_u_x3404_ 1
     x653 c_u_x3405_ 1
     x653 c_u_x3406_ 1
     x653 c_u_x3407_ 1
     x653 c_u_x3408_ 1
     x653 c_u_x3409_ 1
     x653 c_u_x3410_ 1
     x653 c_u_x3413_ 1
     x653 c_u_x3414_ 1
     x653 c_u_x3656_ 1
     x653 c_u_x3657_ 1
     x653 c_u_x3658_ 1
     x653 c_u_x3659_ 1
     x653 c_u_x3660_ 1
     x653 c_u_x3661_ 1
     x653 c_u_x3662_ 1
     x653 c_u_x3665_ 1
     x653 c_u_x3666_ 1
     x653 c_u_x3672_ 1
     x654 c_e_x2508_ -1
     x654 c_u_x2653_ -1
     x654 c_u_x3399_ 1
     x654 c_u_x3403_ 1
     x654 c_u_x3404_ 1
     x654 c_u_x3405_ 1
     x654 c_u_x3406_ 1
     x654 c_u_x3407_ 1
     x654 c_u_x3408_ 1
     x654 c_u_x3409_ 1
     x654 c_u_x3410_ 1
     x654 c_u_x3411_ 1
     x654 c_u_x3414_ 1
     x654 c_u_x3415_ 1
     x654 c_u_x3656_ 1
     x654 c_u_x3657_ 1
     x654 c_u_x3658_ 1
     x654 c_u_x3659_ 1
     x654 c_u_x3660_ 1
     x654 c_u_x3661_ 1
     x654 c_u_x3662_ 1
     x654 c_u_x3663_ 1
     x654 c_u_x3666_ 1
     x654 c_u_x3667_ 1
     x655 c_e_x2508_ -1
     x655 c_u_x2654_ -1
     x655 c_u_x3400_ 1
     x655 c_u_x3403_ 1
     x655 c_u_x3404_ 1
     x655 c_u_x3405_ 1
     x655 c_u_x3406_ 1
     x655 c_u_x3407_ 1
     x655 c_u_x3408_ 1
     x655 c_u_x3409_ 1
     x655 c_u_x3410_ 1
     x655 c_u_x3411_ 1
     x655 c_u_x3412_ 1
     x655 c_u_x3415_ 1
     x655 c_u_x3416_ 1
     x655 c_u_x3420_ 1
     x655 c_u_x3449_ 1
     x655 c_u_x3656_ 1
     x655 c_u_x3657_ 1
     x655 c_u_x3658_ 1
     x655 c_u_x3659_ 1
     x655 c_u_x3660_ 1
     x655 c_u_x3661_ 1
     x655 c_u_x3662_ 1
     x655 c_u_x3663_ 1
     x655 c_u_x3664_ 1
     x655 c_u_x3667_ 1
     x655 c_u_x3668_ 1
     x655 c_u_x3673_ 1
     x656 c_e_x2509_ -1
     x656 c_u_x2570_ -1
     x656 c_u_x3403_ 1
     x656 c_u_x3435_ 1
     x656 c_u_x3439_ 1
     x656 c_u_x3440_ 1
     x656 c_u_x3441_ 1
     x656 c_u_x3442_ 1
     x656 c_u_x3443_ 1
     x656 c_u_x3444_ 1
     x656 c_u_x3445_ 1
     x656 c_u_x3446_ 1
     x656 c_u_x3447_ 1
     x656 c_u_x3448_ 1
     x657 c_e_x2509_ -1
     x657 c_u_x2571_ -1
     x657 c_u_x3404_ 1
     x657 c_u_x3436_ 1
     x657 c_u_x3440_ 1
     x657 c_u_x3441_ 1
     x657 c_u_x3442_ 1
     x657 c_u_x3443_ 1
     x657 c_u_x3444_ 1
     x657 c_u_x3445_ 1
     x657 c_u_x3446_ 1
     x657 c_u_x3447_ 1
     x657 c_u_x3448_ 1
     x658 c_e_x2509_ -1
     x658 c_u_x2572_ -1
     x658 c_u_x3405_ 1
     x658 c_u_x3427_ 1
     x658 c_u_x3431_ 1
     x658 c_u_x3436_ 1
     x658 c_u_x3437_ 1
     x658 c_u_x3441_ 1
     x658 c_u_x3442_ 1
     x658 c_u_x3443_ 1
     x658 c_u_x3444_ 1
     x658 c_u_x3445_ 1
     x658 c_u_x3446_ 1
     x658 c_u_x3447_ 1
     x658 c_u_x3448_ 1
     x659 c_e_x2509_ -1
     x659 c_u_x2591_ -1
     x659 c_u_x3406_ 1
     x659 c_u_x3435_ 1
     x659 c_u_x3440_ 1
     x659 c_u_x3444_ 1
     x659 c_u_x3445_ 1
     x659 c_u_x3446_ 1
     x659 c_u_x3447_ 1
     x659 c_u_x3448_ 1
     x660 c_e_x2509_ -1
     x660 c_u_x2592_ -1
     x660 c_u_x3407_ 1
     x660 c_u_x3441_ 1
     x660 c_u_x3445_ 1
     x660 c_u_x3446_ 1
     x660 c_u_x3447_ 1
     x660 c_u_x3448_ 1
     x661 c_e_x2509_ -1
     x661 c_u_x2593_ -1
     x661 c_u_x3408_ 1
     x661 c_u_x3427_ 1
     x661 c_u_x3431_ 1
     x661 c_u_x3436_ 1
     x661 c_u_x3441_ 1
     x661 c_u_x3442_ 1
     x661 c_u_x3446_ 1
     x661 c_u_x3447_ 1
     x661 c_u_x3448_ 1
     x662 c_e_x2509_ -1
     x662 c_u_x2594_ -1
     x662 c_u_x3409_ 1
     x662 c_u_x3427_ 1
     x662 c_u_x3428_ 1
     x662 c_u_x3431_ 1
     x662 c_u_x3432_ 1
     x662 c_u_x3436_ 1
     x662 c_u_x3437_ 1
     x662 c_u_x3441_ 1
     x662 c_u_x3442_ 1
     x662 c_u_x3443_ 1
     x662 c_u_x3446_ 1
     x662 c_u_x3447_ 1
     x662 c_u_x3448_ 1
     x663 c_e_x2509_ -1
     x663 c_u_x2611_ -1
     x663 c_u_x3410_ 1
     x663 c_u_x3424_ 1
     x663 c_u_x3429_ 1
     x663 c_u_x3430_ 1
     x663 c_u_x3434_ 1
     x663 c_u_x3435_ 1
     x663 c_u_x3439_ 1
     x663 c_u_x3440_ 1
     x663 c_u_x3444_ 1
     x663 c_u_x3445_ 1
     x663 c_u_x3447_ 1
     x663 c_u_x3448_ 1
     x664 c_e_x2509_ -1
     x664 c_u_x2612_ -1
     x664 c_u_x3411_ 1
     x664 c_u_x3430_ 1
     x664 c_u_x3435_ 1
     x664 c_u_x3440_ 1
     x664 c_u_x3445_ 1
     x664 c_u_x3448_ 1
     x665 c_e_x2509_ -1
     x665 c_u_x2613_ -1
     x665 c_u_x2770_ -1
     x665 c_u_x3412_ 1
     x665 c_u_x3427_ 1
     x666 c_e_x2509_ -1
     x666 c_u_x2614_ -1
     x666 c_u_x3427_ 1
     x666 c_u_x3428_ 1
     x666 c_u_x3431_ 1
     x666 c_u_x3436_ 1
     x666 c_u_x3441_ 1
     x666 c_u_x3446_ 1
     x667 c_e_x2509_ -1
     x667 c_u_x2615_ -1
     x667 c_u_x3413_ 1
     x667 c_u_x3427_ 1
     x667 c_u_x3428_ 1
     x667 c_u_x3429_ 1
     x667 c_u_x3431_ 1
     x667 c_u_x3432_ 1
     x667 c_u_x3436_ 1
     x667 c_u_x3437_ 1
     x667 c_u_x3441_ 1
     x667 c_u_x3442_ 1
     x667 c_u_x3446_ 1
     x667 c_u_x3447_ 1
     x668 c_e_x2509_ -1
     x668 c_u_x2616_ -1
     x668 c_u_x3414_ 1
     x668 c_u_x3427_ 1
     x668 c_u_x3428_ 1
     x668 c_u_x3429_ 1
     x668 c_u_x3430_ 1
     x668 c_u_x3431_ 1
     x668 c_u_x3432_ 1
     x668 c_u_x3433_ 1
     x668 c_u_x3436_ 1
     x668 c_u_x3437_ 1
     x668 c_u_x3438_ 1
     x668 c_u_x3441_ 1
     x668 c_u_x3442_ 1
     x668 c_u_x3443_ 1
     x668 c_u_x3446_ 1
     x668 c_u_x3447_ 1
     x668 c_u_x3448_ 1
     x668 c_u_x3472_ 1
     x668 c_u_x3473_ 1
     x668 c_u_x3474_ 1
     x669 c_e_x2509_ -1
     x669 c_u_x2634_ -1
     x669 c_u_x3415_ 1
     x669 c_u_x3425_ 1
     x669 c_u_x3427_ 1
     x669 c_u_x3428_ 1
     x669 c_u_x3429_ 1
     x669 c_u_x3430_ 1
     x669 c_u_x3433_ 1
     x669 c_u_x3434_ 1
     x669 c_u_x3435_ 1
     x669 c_u_x3439_ 1
     x669 c_u_x3440_ 1
     x669 c_u_x3444_ 1
     x669 c_u_x3445_ 1
     x669 c_u_x3448_ 1
     x670 c_e_x2509_ -1
     x670 c_u_x2635_ -1
     x670 c_u_x3416_ 1
     x670 c_u_x3427_ 1
     x670 c_u_x3428_ 1
     x670 c_u_x3429_ 1
     x670 c_u_x3430_ 1
     x670 c_u_x3434_ 1
     x670 c_u_x3435_ 1
     x670 c_u_x3440_ 1
     x670 c_u_x3445_ 1
     x671 c_e_x2509_ -1
     x671 c_u_x2636_ -1
     x671 c_u_x2770_ -1
     x671 c_u_x3417_ 1
     x671 c_u_x3427_ 1
     x671 c_u_x3428_ 1
     x671 c_u_x3429_ 1
     x671 c_u_x3430_ 1
     x671 c_u_x3431_ 1
     x671 c_u_x3435_ 1
     x672 c_e_x2509_ -1
     x672 c_u_x2637_ -1
     x672 c_u_x3418_ 1
     x672 c_u_x3427_ 1
     x672 c_u_x3428_ 1
     x672 c_u_x3429_ 1
     x672 c_u_x3430_ 1
     x672 c_u_x3431_ 1
     x672 c_u_x3432_ 1
     x672 c_u_x3436_ 1
     x672 c_u_x3441_ 1
     x673 c_e_x2509_ -1
     x673 c_u_x2638_ -1
     x673 c_u_x2761_ -1
     x673 c_u_x3419_ 1
     x673 c_u_x3427_ 1
     x673 c_u_x3428_ 1
     x673 c_u_x3429_ 1
     x673 c_u_x3430_ 1
     x673 c_u_x3431_ 1
     x673 c_u_x3432_ 1
     x673 c_u_x3433_ 1
     x673 c_u_x3436_ 1
     x673 c_u_x3437_ 1
     x673 c_u_x3441_ 1
     x673 c_u_x3442_ 1
     x673 c_u_x3446_ 1
     x674 c_e_x2509_ -1
     x674 c_u_x2651_ -1
     x674 c_u_x3420_ 1
     x674 c_u_x3426_ 1
     x674 c_u_x3427_ 1
     x674 c_u_x3428_ 1
     x674 c_u_x3429_ 1
     x674 c_u_x3430_ 1
     x674 c_u_x3431_ 1
     x674 c_u_x3432_ 1
     x674 c_u_x3433_ 1
     x674 c_u_x3434_ 1
     x674 c_u_x3435_ 1
     x674 c_u_x3439_ 1
     x674 c_u_x3440_ 1
     x674 c_u_x3445_ 1
     x675 c_e_x2509_ -1
     x675 c_u_x2652_ -1
     x675 c_u_x3421_ 1
     x675 c_u_x3427_ 1
     x675 c_u_x3428_ 1
     x675 c_u_x3429_ 1
     x675 c_u_x3430_ 1
     x675 c_u_x3431_ 1
     x675 c_u_x3432_ 1
     x675 c_u_x3433_ 1
     x675 c_u_x3434_ 1
     x675 c_u_x3435_ 1
     x675 c_u_x3436_ 1
     x675 c_u_x3440_ 1
     x676 c_e_x2509_ -1
     x676 c_u_x2653_ -1
     x676 c_u_x3422_ 1
     x676 c_u_x3427_ 1
     x676 c_u_x3428_ 1
     x676 c_u_x3429_ 1
     x676 c_u_x3430_ 1
     x676 c_u_x3431_ 1
     x676 c_u_x3432_ 1
     x676 c_u_x3433_ 1
     x676 c_u_x3434_ 1
     x676 c_u_x3435_ 1
     x676 c_u_x3436_ 1
     x676 c_u_x3437_ 1
     x676 c_u_x3441_ 1
     x677 c_e_x2509_ -1
     x677 c_u_x2654_ -1
     x677 c_u_x3423_ 1
     x677 c_u_x3427_ 1
     x677 c_u_x3428_ 1
     x677 c_u_x3429_ 1
     x677 c_u_x3430_ 1
     x677 c_u_x3431_ 1
     x677 c_u_x3432_ 1
     x677 c_u_x3433_ 1
     x677 c_u_x3434_ 1
     x677 c_u_x3435_ 1
     x677 c_u_x3436_ 1
     x677 c_u_x3437_ 1
     x677 c_u_x3438_ 1
     x677 c_u_x3441_ 1
     x677 c_u_x3442_ 1
     x677 c_u_x3446_ 1
     x677 c_u_x3471_ 1
     x677 c_u_x3472_ 1
     x678 c_e_x2511_ -1
     x678 c_u_x2569_ -1
     x678 c_u_x3427_ 1
     x678 c_u_x3449_ 1
     x678 c_u_x3453_ 1
     x678 c_u_x3458_ 1
     x678 c_u_x3462_ 1
     x678 c_u_x3463_ 1
     x678 c_u_x3464_ 1
     x678 c_u_x3465_ 1
     x678 c_u_x3466_ 1
     x678 c_u_x3467_ 1
     x678 c_u_x3468_ 1
     x678 c_u_x3469_ 1
     x678 c_u_x3470_ 1
     x679 c_e_x2511_ -1
     x679 c_u_x2570_ -1
     x679 c_u_x3428_ 1
     x679 c_u_x3459_ 1
     x679 c_u_x3463_ 1
     x679 c_u_x3464_ 1
     x679 c_u_x3465_ 1
     x679 c_u_x3466_ 1
     x679 c_u_x3467_ 1
     x679 c_u_x3468_ 1
     x679 c_u_x3469_ 1
     x679 c_u_x3470_ 1
     x680 c_e_x2511_ -1
     x680 c_u_x2571_ -1
     x680 c_u_x3429_ 1
     x680 c_u_x3454_ 1
     x680 c_u_x3459_ 1
     x680 c_u_x3460_ 1
     x680 c_u_x3464_ 1
     x680 c_u_x3465_ 1
     x680 c_u_x3466_ 1
     x680 c_u_x3467_ 1
     x680 c_u_x3468_ 1
     x680 c_u_x3469_ 1
     x680 c_u_x3470_ 1
     x681 c_e_x2511_ -1
     x681 c_u_x2572_ -1
     x681 c_u_x3430_ 1
     x681 c_u_x3450_ 1
     x681 c_u_x3454_ 1
     x681 c_u_x3455_ 1
     x681 c_u_x3459_ 1
     x681 c_u_x3460_ 1
     x681 c_u_x3461_ 1
     x681 c_u_x3464_ 1
     x681 c_u_x3465_ 1
     x681 c_u_x3466_ 1
     x681 c_u_x3467_ 1
     x681 c_u_x3468_ 1
     x681 c_u_x3469_ 1
     x681 c_u_x3470_ 1
     x682 c_e_x2511_ -1
     x682 c_u_x2590_ -1
     x682 c_u_x3431_ 1
     x682 c_u_x3453_ 1
     x682 c_u_x3458_ 1
     x682 c_u_x3463_ 1
     x682 c_u_x3467_ 1
     x682 c_u_x3468_ 1
     x682 c_u_x3469_ 1
     x682 c_u_x3470_ 1
     x683 c_e_x2511_ -1
     x683 c_u_x2591_ -1
     x683 c_u_x3432_ 1
     x683 c_u_x3464_ 1
     x683 c_u_x3468_ 1
     x683 c_u_x3469_ 1
     x683 c_u_x3470_ 1
     x684 c_e_x2511_ -1
     x684 c_u_x2592_ -1
     x684 c_u_x3433_ 1
     x684 c_u_x3454_ 1
     x684 c_u_x3459_ 1
     x684 c_u_x3464_ 1
     x684 c_u_x3465_ 1
     x684 c_u_x3469_ 1
     x684 c_u_x3470_ 1
     x685 c_e_x2511_ -1
     x685 c_u_x2593_ -1
     x685 c_u_x3434_ 1
     x685 c_u_x3450_ 1
     x685 c_u_x3454_ 1
     x685 c_u_x3455_ 1
     x685 c_u_x3459_ 1
     x685 c_u_x3460_ 1
     x685 c_u_x3464_ 1
     x685 c_u_x3465_ 1
     x685 c_u_x3466_ 1
     x685 c_u_x3469_ 1
     x685 c_u_x3470_ 1
     x686 c_e_x2511_ -1
     x686 c_u_x2594_ -1
     x686 c_u_x3435_ 1
     x686 c_u_x3450_ 1
     x686 c_u_x3451_ 1
     x686 c_u_x3454_ 1
     x686 c_u_x3455_ 1
     x686 c_u_x3456_ 1
     x686 c_u_x3459_ 1
     x686 c_u_x3460_ 1
     x686 c_u_x3461_ 1
     x686 c_u_x3464_ 1
     x686 c_u_x3465_ 1
     x686 c_u_x3466_ 1
     x686 c_u_x3467_ 1
     x686 c_u_x3469_ 1
     x686 c_u_x3470_ 1
     x686 c_u_x3496_ 1
     x687 c_e_x2511_ -1
     x687 c_u_x2611_ -1
     x687 c_u_x3436_ 1
     x687 c_u_x3452_ 1
     x687 c_u_x3453_ 1
     x687 c_u_x3458_ 1
     x687 c_u_x3463_ 1
     x687 c_u_x3468_ 1
     x687 c_u_x3470_ 1
     x688 c_e_x2511_ -1
     x688 c_u_x2612_ -1
     x688 c_u_x3437_ 1
     x688 c_u_x3453_ 1
     x689 c_e_x2511_ -1
     x689 c_u_x2613_ -1
     x689 c_u_x2770_ -1
     x689 c_u_x3438_ 1
     x689 c_u_x3450_ 1
     x689 c_u_x3454_ 1
     x689 c_u_x3459_ 1
     x689 c_u_x3464_ 1
     x690 c_e_x2511_ -1
     x690 c_u_x2614_ -1
     x690 c_u_x3439_ 1
     x690 c_u_x3450_ 1
     x690 c_u_x3451_ 1
     x690 c_u_x3454_ 1
     x690 c_u_x3455_ 1
     x690 c_u_x3459_ 1
     x690 c_u_x3460_ 1
     x690 c_u_x3464_ 1
     x690 c_u_x3465_ 1
     x690 c_u_x3469_ 1
     x691 c_e_x2511_ -1
     x691 c_u_x2615_ -1
     x691 c_u_x3440_ 1
     x691 c_u_x3450_ 1
     x691 c_u_x3451_ 1
     x691 c_u_x3452_ 1
     x691 c_u_x3454_ 1
     x691 c_u_x3455_ 1
     x691 c_u_x3456_ 1
     x691 c_u_x3459_ 1
     x691 c_u_x3460_ 1
     x691 c_u_x3461_ 1
     x691 c_u_x3464_ 1
     x691 c_u_x3465_ 1
     x691 c_u_x3466_ 1
     x691 c_u_x3469_ 1
     x691 c_u_x3470_ 1
     x691 c_u_x3496_ 1
     x692 c_e_x2511_ -1
     x692 c_u_x2634_ -1
     x692 c_u_x3441_ 1
     x692 c_u_x3450_ 1
     x692 c_u_x3451_ 1
     x692 c_u_x3452_ 1
     x692 c_u_x3453_ 1
     x692 c_u_x3457_ 1
     x692 c_u_x3458_ 1
     x692 c_u_x3463_ 1
     x692 c_u_x3468_ 1
     x693 c_e_x2511_ -1
     x693 c_u_x2635_ -1
     x693 c_u_x3442_ 1
     x693 c_u_x3450_ 1
     x693 c_u_x3451_ 1
     x693 c_u_x3452_ 1
     x693 c_u_x3453_ 1
     x693 c_u_x3454_ 1
     x693 c_u_x3458_ 1
     x694 c_e_x2511_ -1
     x694 c_u_x2636_ -1
     x694 c_u_x2770_ -1
     x694 c_u_x3443_ 1
     x694 c_u_x3450_ 1
     x694 c_u_x3451_ 1
     x694 c_u_x3452_ 1
     x694 c_u_x3453_ 1
     x694 c_u_x3454_ 1
     x694 c_u_x3455_ 1
     x694 c_u_x3459_ 1
     x694 c_u_x3464_ 1
     x695 c_e_x2511_ -1
     x695 c_u_x2637_ -1
     x695 c_u_x3444_ 1
     x695 c_u_x3450_ 1
     x695 c_u_x3451_ 1
     x695 c_u_x3452_ 1
     x695 c_u_x3453_ 1
     x695 c_u_x3454_ 1
     x695 c_u_x3455_ 1
     x695 c_u_x3456_ 1
     x695 c_u_x3459_ 1
     x695 c_u_x3460_ 1
     x695 c_u_x3464_ 1
     x695 c_u_x3465_ 1
     x696 c_e_x2511_ -1
     x696 c_u_x2638_ -1
     x696 c_u_x2761_ -1
     x696 c_u_x3445_ 1
     x696 c_u_x3450_ 1
     x696 c_u_x3451_ 1
     x696 c_u_x3452_ 1
     x696 c_u_x3453_ 1
     x696 c_u_x3454_ 1
     x696 c_u_x3455_ 1
     x696 c_u_x3456_ 1
     x696 c_u_x3457_ 1
     x696 c_u_x3459_ 1
     x696 c_u_x3460_ 1
     x696 c_u_x3461_ 1
     x696 c_u_x3464_ 1
     x696 c_u_x3465_ 1
     x696 c_u_x3466_ 1
     x696 c_u_x3469_ 1
     x696 c_u_x3495_ 1
     x696 c_u_x3496_ 1
     x697 c_e_x2511_ -1
     x697 c_u_x2651_ -1
     x697 c_u_x3446_ 1
     x697 c_u_x3450_ 1
     x697 c_u_x3451_ 1
     x697 c_u_x3452_ 1
     x697 c_u_x3453_ 1
     x697 c_u_x3454_ 1
     x697 c_u_x3455_ 1
     x697 c_u_x3456_ 1
     x697 c_u_x3457_ 1
     x697 c_u_x3458_ 1
     x697 c_u_x3459_ 1
     x697 c_u_x3463_ 1
     x698 c_e_x2511_ -1
     x698 c_u_x2652_ -1
     x698 c_u_x3447_ 1
     x698 c_u_x3450_ 1
     x698 c_u_x3451_ 1
     x698 c_u_x3452_ 1
     x698 c_u_x3453_ 1
     x698 c_u_x3454_ 1
     x698 c_u_x3455_ 1
     x698 c_u_x3456_ 1
     x698 c_u_x3457_ 1
     x698 c_u_x3458_ 1
     x698 c_u_x3459_ 1
     x698 c_u_x3460_ 1
     x698 c_u_x3464_ 1
     x699 c_e_x2511_ -1
     x699 c_u_x2653_ -1
     x699 c_u_x3448_ 1
     x699 c_u_x3450_ 1
     x699 c_u_x3451_ 1
     x699 c_u_x3452_ 1
     x699 c_u_x3453_ 1
     x699 c_u_x3454_ 1
     x699 c_u_x3455_ 1
     x699 c_u_x3456_ 1
     x699 c_u_x3457_ 1
     x699 c_u_x3458_ 1
     x699 c_u_x3459_ 1
     x699 c_u_x3460_ 1
     x699 c_u_x3461_ 1
     x699 c_u_x3464_ 1
     x699 c_u_x3465_ 1
     x699 c_u_x3495_ 1
     x699 c_u_x3496_ 1
     x700 c_e_x2513_ -1
     x700 c_u_x2569_ -1
     x700 c_u_x3450_ 1
     x700 c_u_x3471_ 1
     x700 c_u_x3479_ 1
     x700 c_u_x3485_ 1
     x700 c_u_x3489_ 1
     x700 c_u_x3490_ 1
     x700 c_u_x3491_ 1
     x700 c_u_x3492_ 1
     x700 c_u_x3493_ 1
     x700 c_u_x3494_ 1
     x701 c_e_x2513_ -1
     x701 c_u_x2570_ -1
     x701 c_u_x3451_ 1
     x701 c_u_x3480_ 1
     x701 c_u_x3486_ 1
     x701 c_u_x3490_ 1
     x701 c_u_x3491_ 1
     x701 c_u_x3492_ 1
     x701 c_u_x3493_ 1
     x701 c_u_x3494_ 1
     x702 c_e_x2513_ -1
     x702 c_u_x2571_ -1
     x702 c_u_x3452_ 1
     x702 c_u_x3475_ 1
     x702 c_u_x3480_ 1
     x702 c_u_x3481_ 1
     x702 c_u_x3486_ 1
     x702 c_u_x3487_ 1
     x702 c_u_x3491_ 1
     x702 c_u_x3492_ 1
     x702 c_u_x3493_ 1
     x702 c_u_x3494_ 1
     x703 c_e_x2513_ -1
     x703 c_u_x2572_ -1
     x703 c_u_x3453_ 1
     x703 c_u_x3475_ 1
     x703 c_u_x3476_ 1
     x703 c_u_x3480_ 1
     x703 c_u_x3481_ 1
     x703 c_u_x3482_ 1
     x703 c_u_x3486_ 1
     x703 c_u_x3487_ 1
     x703 c_u_x3488_ 1
     x703 c_u_x3491_ 1
     x703 c_u_x3492_ 1
     x703 c_u_x3493_ 1
     x703 c_u_x3494_ 1
     x704 c_e_x2513_ -1
     x704 c_u_x2589_ -1
     x704 c_u_x3454_ 1
     x704 c_u_x3472_ 1
     x704 c_u_x3478_ 1
     x704 c_u_x3479_ 1
     x704 c_u_x3484_ 1
     x704 c_u_x3485_ 1
     x704 c_u_x3489_ 1
     x704 c_u_x3490_ 1
     x704 c_u_x3493_ 1
     x704 c_u_x3494_ 1
     x705 c_e_x2513_ -1
     x705 c_u_x2590_ -1
     x705 c_u_x3455_ 1
     x705 c_u_x3479_ 1
     x705 c_u_x3485_ 1
     x705 c_u_x3490_ 1
     x705 c_u_x3494_ 1
     x706 c_e_x2513_ -1
     x706 c_u_x2591_ -1
     x706 c_u_x3456_ 1
     x706 c_u_x3480_ 1
     x706 c_u_x3491_ 1
     x707 c_e_x2513_ -1
     x707 c_u_x2592_ -1
     x707 c_u_x3457_ 1
     x707 c_u_x3475_ 1
     x707 c_u_x3480_ 1
     x707 c_u_x3481_ 1
     x707 c_u_x3486_ 1
     x707 c_u_x3491_ 1
     x707 c_u_x3492_ 1
     x708 c_e_x2513_ -1
     x708 c_u_x2593_ -1
     x708 c_u_x3458_ 1
     x708 c_u_x3475_ 1
     x708 c_u_x3476_ 1
     x708 c_u_x3480_ 1
     x708 c_u_x3481_ 1
     x708 c_u_x3482_ 1
     x708 c_u_x3486_ 1
     x708 c_u_x3487_ 1
     x708 c_u_x3491_ 1
     x708 c_u_x3492_ 1
     x708 c_u_x3493_ 1
     x709 c_e_x2513_ -1
     x709 c_u_x2610_ -1
     x709 c_u_x3459_ 1
     x709 c_u_x3473_ 1
     x709 c_u_x3477_ 1
     x709 c_u_x3478_ 1
     x709 c_u_x3479_ 1
     x709 c_u_x3484_ 1
     x709 c_u_x3485_ 1
     x709 c_u_x3489_ 1
     x709 c_u_x3490_ 1
     x709 c_u_x3494_ 1
     x710 c_e_x2513_ -1
     x710 c_u_x2611_ -1
     x710 c_u_x3460_ 1
     x710 c_u_x3478_ 1
     x710 c_u_x3479_ 1
     x710 c_u_x3485_ 1
     x710 c_u_x3490_ 1
     x711 c_e_x2513_ -1
     x711 c_u_x2612_ -1
     x711 c_u_x3461_ 1
     x711 c_u_x3475_ 1
     x711 c_u_x3479_ 1
     x711 c_u_x3480_ 1
     x712 c_e_x2513_ -1
     x712 c_u_x2613_ -1
     x712 c_u_x2770_ -1
     x712 c_u_x3462_ 1
     x712 c_u_x3475_ 1
     x712 c_u_x3476_ 1
     x712 c_u_x3480_ 1
     x712 c_u_x3481_ 1
     x712 c_u_x3486_ 1
     x712 c_u_x3491_ 1
     x713 c_e_x2513_ -1
     x713 c_u_x2614_ -1
     x713 c_u_x3463_ 1
     x713 c_u_x3475_ 1
     x713 c_u_x3476_ 1
     x713 c_u_x3477_ 1
     x713 c_u_x3480_ 1
     x713 c_u_x3481_ 1
     x713 c_u_x3482_ 1
     x713 c_u_x3486_ 1
     x713 c_u_x3487_ 1
     x713 c_u_x3491_ 1
     x713 c_u_x3492_ 1
     x714 c_e_x2513_ -1
     x714 c_u_x2633_ -1
     x714 c_u_x3464_ 1
     x714 c_u_x3474_ 1
     x714 c_u_x3475_ 1
     x714 c_u_x3476_ 1
     x714 c_u_x3477_ 1
     x714 c_u_x3478_ 1
     x714 c_u_x3479_ 1
     x714 c_u_x3483_ 1
     x714 c_u_x3484_ 1
     x714 c_u_x3485_ 1
     x714 c_u_x3489_ 1
     x714 c_u_x3490_ 1
     x714 c_u_x3494_ 1
     x715 c_e_x2513_ -1
     x715 c_u_x2634_ -1
     x715 c_u_x3465_ 1
     x715 c_u_x3475_ 1
     x715 c_u_x3476_ 1
     x715 c_u_x3477_ 1
     x715 c_u_x3478_ 1
     x715 c_u_x3479_ 1
     x715 c_u_x3480_ 1
     x715 c_u_x3484_ 1
     x715 c_u_x3485_ 1
     x715 c_u_x3490_ 1
     x716 c_e_x2513_ -1
     x716 c_u_x2635_ -1
     x716 c_u_x3466_ 1
     x716 c_u_x3475_ 1
     x716 c_u_x3476_ 1
     x716 c_u_x3477_ 1
     x716 c_u_x3478_ 1
     x716 c_u_x3479_ 1
     x716 c_u_x3480_ 1
     x716 c_u_x3481_ 1
     x716 c_u_x3485_ 1
     x717 c_e_x2513_ -1
     x717 c_u_x2636_ -1
     x717 c_u_x2770_ -1
     x717 c_u_x3467_ 1
     x717 c_u_x3475_ 1
     x717 c_u_x3476_ 1
     x717 c_u_x3477_ 1
     x717 c_u_x3478_ 1
     x717 c_u_x3479_ 1
     x717 c_u_x3480_ 1
     x717 c_u_x3481_ 1
     x717 c_u_x3482_ 1
     x717 c_u_x3486_ 1
     x717 c_u_x3491_ 1
     x718 c_e_x2513_ -1
     x718 c_u_x2637_ -1
     x718 c_u_x3468_ 1
     x718 c_u_x3475_ 1
     x718 c_u_x3476_ 1
     x718 c_u_x3477_ 1
     x718 c_u_x3478_ 1
     x718 c_u_x3479_ 1
     x718 c_u_x3480_ 1
     x718 c_u_x3481_ 1
     x718 c_u_x3482_ 1
     x718 c_u_x3483_ 1
     x718 c_u_x3486_ 1
     x718 c_u_x3487_ 1
     x718 c_u_x3491_ 1
     x718 c_u_x3492_ 1
     x718 c_u_x3515_ 1
     x719 c_e_x2513_ -1
     x719 c_u_x2651_ -1
     x719 c_u_x3469_ 1
     x719 c_u_x3475_ 1
     x719 c_u_x3476_ 1
     x719 c_u_x3477_ 1
     x719 c_u_x3478_ 1
     x719 c_u_x3479_ 1
     x719 c_u_x3480_ 1
     x719 c_u_x3481_ 1
     x719 c_u_x3482_ 1
     x719 c_u_x3483_ 1
     x719 c_u_x3484_ 1
     x719 c_u_x3485_ 1
     x719 c_u_x3486_ 1
     x719 c_u_x3490_ 1
     x720 c_e_x2513_ -1
     x720 c_u_x2652_ -1
     x720 c_u_x3470_ 1
     x720 c_u_x3475_ 1
     x720 c_u_x3476_ 1
     x720 c_u_x3477_ 1
     x720 c_u_x3478_ 1
     x720 c_u_x3479_ 1
     x720 c_u_x3480_ 1
     x720 c_u_x3481_ 1
     x720 c_u_x3482_ 1
     x720 c_u_x3483_ 1
     x720 c_u_x3484_ 1
     x720 c_u_x3485_ 1
     x720 c_u_x3486_ 1
     x720 c_u_x3487_ 1
     x720 c_u_x3491_ 1
     x720 c_u_x3515_ 1
     x721 c_e_x2515_ -1
     x721 c_u_x2568_ -1
     x721 c_u_x3475_ 1
     x721 c_u_x3495_ 1
     x721 c_u_x3501_ 1
     x721 c_u_x3506_ 1
     x721 c_u_x3510_ 1
     x721 c_u_x3511_ 1
     x721 c_u_x3512_ 1
     x721 c_u_x3513_ 1
     x721 c_u_x3514_ 1
     x722 c_e_x2515_ -1
     x722 c_u_x2569_ -1
     x722 c_u_x3476_ 1
     x722 c_u_x3507_ 1
     x722 c_u_x3511_ 1
     x722 c_u_x3512_ 1
     x722 c_u_x3513_ 1
     x722 c_u_x3514_ 1
     x723 c_e_x2515_ -1
     x723 c_u_x2570_ -1
     x723 c_u_x3477_ 1
     x723 c_u_x3497_ 1
     x723 c_u_x3502_ 1
     x723 c_u_x3507_ 1
     x723 c_u_x3508_ 1
     x723 c_u_x3512_ 1
     x723 c_u_x3513_ 1
     x723 c_u_x3514_ 1
     x724 c_e_x2515_ -1
     x724 c_u_x2571_ -1
     x724 c_u_x3478_ 1
     x724 c_u_x3497_ 1
     x724 c_u_x3498_ 1
     x724 c_u_x3502_ 1
     x724 c_u_x3503_ 1
     x724 c_u_x3507_ 1
     x724 c_u_x3508_ 1
     x724 c_u_x3509_ 1
     x724 c_u_x3512_ 1
     x724 c_u_x3513_ 1
     x724 c_u_x3514_ 1
     x725 c_e_x2515_ -1
     x725 c_u_x2572_ -1
     x725 c_u_x3479_ 1
     x725 c_u_x3497_ 1
     x725 c_u_x3498_ 1
     x725 c_u_x3499_ 1
     x725 c_u_x3502_ 1
     x725 c_u_x3503_ 1
     x725 c_u_x3504_ 1
     x725 c_u_x3507_ 1
     x725 c_u_x3508_ 1
     x725 c_u_x3509_ 1
     x725 c_u_x3510_ 1
     x725 c_u_x3512_ 1
     x725 c_u_x3513_ 1
     x725 c_u_x3514_ 1
     x725 c_u_x3561_ 1
     x725 c_u_x3562_ 1
     x725 c_u_x3563_ 1
     x726 c_e_x2515_ -1
     x726 c_u_x2588_ -1
     x726 c_u_x3480_ 1
     x726 c_u_x3496_ 1
     x726 c_u_x3500_ 1
     x726 c_u_x3501_ 1
     x726 c_u_x3505_ 1
     x726 c_u_x3506_ 1
     x726 c_u_x3510_ 1
     x726 c_u_x3511_ 1
     x726 c_u_x3513_ 1
     x726 c_u_x3514_ 1
     x727 c_e_x2515_ -1
     x727 c_u_x2589_ -1
     x727 c_u_x3481_ 1
     x727 c_u_x3501_ 1
     x727 c_u_x3506_ 1
     x727 c_u_x3511_ 1
     x727 c_u_x3514_ 1
     x728 c_e_x2515_ -1
     x728 c_u_x2590_ -1
     x728 c_u_x3482_ 1
     x729 c_e_x2515_ -1
     x729 c_u_x2591_ -1
     x729 c_u_x3483_ 1
     x729 c_u_x3497_ 1
     x729 c_u_x3502_ 1
     x729 c_u_x3507_ 1
     x729 c_u_x3512_ 1
     x730 c_e_x2515_ -1
     x730 c_u_x2592_ -1
     x730 c_u_x3484_ 1
     x730 c_u_x3497_ 1
     x730 c_u_x3498_ 1
     x730 c_u_x3502_ 1
     x730 c_u_x3503_ 1
     x730 c_u_x3507_ 1
     x730 c_u_x3508_ 1
     x730 c_u_x3512_ 1
     x730 c_u_x3513_ 1
     x731 c_e_x2515_ -1
     x731 c_u_x2593_ -1
     x731 c_u_x3485_ 1
     x731 c_u_x3497_ 1
     x731 c_u_x3498_ 1
     x731 c_u_x3499_ 1
     x731 c_u_x3502_ 1
     x731 c_u_x3503_ 1
     x731 c_u_x3504_ 1
     x731 c_u_x3507_ 1
     x731 c_u_x3508_ 1
     x731 c_u_x3509_ 1
     x731 c_u_x3512_ 1
     x731 c_u_x3513_ 1
     x731 c_u_x3514_ 1
     x731 c_u_x3561_ 1
     x731 c_u_x3562_ 1
     x732 c_e_x2515_ -1
     x732 c_u_x2610_ -1
     x732 c_u_x3486_ 1
     x732 c_u_x3500_ 1
     x732 c_u_x3501_ 1
     x732 c_u_x3506_ 1
     x732 c_u_x3511_ 1
     x733 c_e_x2515_ -1
     x733 c_u_x2611_ -1
     x733 c_u_x3487_ 1
     x733 c_u_x3497_ 1
     x733 c_u_x3501_ 1
     x734 c_e_x2515_ -1
     x734 c_u_x2612_ -1
     x734 c_u_x3488_ 1
     x734 c_u_x3497_ 1
     x734 c_u_x3498_ 1
     x734 c_u_x3502_ 1
     x734 c_u_x3507_ 1
     x735 c_e_x2515_ -1
     x735 c_u_x2613_ -1
     x735 c_u_x2770_ -1
     x735 c_u_x3489_ 1
     x735 c_u_x3497_ 1
     x735 c_u_x3498_ 1
     x735 c_u_x3499_ 1
     x735 c_u_x3502_ 1
     x735 c_u_x3503_ 1
     x735 c_u_x3507_ 1
     x735 c_u_x3508_ 1
     x735 c_u_x3512_ 1
     x736 c_e_x2515_ -1
     x736 c_u_x2614_ -1
     x736 c_u_x3490_ 1
     x736 c_u_x3497_ 1
     x736 c_u_x3498_ 1
     x736 c_u_x3499_ 1
     x736 c_u_x3500_ 1
     x736 c_u_x3502_ 1
     x736 c_u_x3503_ 1
     x736 c_u_x3504_ 1
     x736 c_u_x3507_ 1
     x736 c_u_x3508_ 1
     x736 c_u_x3509_ 1
     x736 c_u_x3512_ 1
     x736 c_u_x3513_ 1
     x736 c_u_x3561_ 1
     x736 c_u_x3562_ 1
     x737 c_e_x2515_ -1
     x737 c_u_x2633_ -1
     x737 c_u_x3491_ 1
     x737 c_u_x3497_ 1
     x737 c_u_x3498_ 1
     x737 c_u_x3499_ 1
     x737 c_u_x3500_ 1
     x737 c_u_x3501_ 1
     x737 c_u_x3505_ 1
     x737 c_u_x3506_ 1
     x737 c_u_x3511_ 1
     x738 c_e_x2515_ -1
     x738 c_u_x2634_ -1
     x738 c_u_x3492_ 1
     x738 c_u_x3497_ 1
     x738 c_u_x3498_ 1
     x738 c_u_x3499_ 1
     x738 c_u_x3500_ 1
     x738 c_u_x3501_ 1
     x738 c_u_x3502_ 1
     x738 c_u_x3506_ 1
     x739 c_e_x2515_ -1
     x739 c_u_x2635_ -1
     x739 c_u_x3493_ 1
     x739 c_u_x3497_ 1
     x739 c_u_x3498_ 1
     x739 c_u_x3499_ 1
     x739 c_u_x3500_ 1
     x739 c_u_x3501_ 1
     x739 c_u_x3502_ 1
     x739 c_u_x3503_ 1
     x739 c_u_x3507_ 1
     x740 c_e_x2515_ -1
     x740 c_u_x2636_ -1
     x740 c_u_x2770_ -1
     x740 c_u_x3494_ 1
     x740 c_u_x3497_ 1
     x740 c_u_x3498_ 1
     x740 c_u_x3499_ 1
     x740 c_u_x3500_ 1
     x740 c_u_x3501_ 1
     x740 c_u_x3502_ 1
     x740 c_u_x3503_ 1
     x740 c_u_x3504_ 1
     x740 c_u_x3507_ 1
     x740 c_u_x3508_ 1
     x740 c_u_x3512_ 1
     x740 c_u_x3561_ 1
     x741 c_e_x2517_ -1
     x741 c_u_x2567_ -1
     x741 c_u_x3497_ 1
     x741 c_u_x3515_ 1
     x741 c_u_x3519_ 1
     x741 c_u_x3520_ 1
     x741 c_u_x3523_ 1
     x741 c_u_x3524_ 1
     x741 c_u_x3527_ 1
     x741 c_u_x3528_ 1
     x741 c_u_x3529_ 1
     x741 c_u_x3546_ 1
     x741 c_u_x3547_ 1
     x741 c_u_x3551_ 1
     x741 c_u_x3552_ 1
     x741 c_u_x3555_ 1
     x741 c_u_x3556_ 1
     x741 c_u_x3557_ 1
     x741 c_u_x3558_ 1
     x741 c_u_x3559_ 1
     x741 c_u_x3560_ 1
     x742 c_e_x2517_ -1
     x742 c_u_x2568_ -1
     x742 c_u_x3498_ 1
     x742 c_u_x3520_ 1
     x742 c_u_x3524_ 1
     x742 c_u_x3528_ 1
     x742 c_u_x3529_ 1
     x742 c_u_x3547_ 1
     x742 c_u_x3552_ 1
     x742 c_u_x3556_ 1
     x742 c_u_x3557_ 1
     x742 c_u_x3558_ 1
     x742 c_u_x3559_ 1
     x742 c_u_x3560_ 1
     x743 c_e_x2517_ -1
     x743 c_u_x2569_ -1
     x743 c_u_x3499_ 1
     x743 c_u_x3525_ 1
     x743 c_u_x3529_ 1
     x743 c_u_x3542_ 1
     x743 c_u_x3548_ 1
     x743 c_u_x3553_ 1
     x743 c_u_x3557_ 1
     x743 c_u_x3558_ 1
     x743 c_u_x3559_ 1
     x743 c_u_x3560_ 1
     x744 c_e_x2517_ -1
     x744 c_u_x2570_ -1
     x744 c_u_x3500_ 1
     x744 c_u_x3516_ 1
     x744 c_u_x3521_ 1
     x744 c_u_x3525_ 1
     x744 c_u_x3526_ 1
     x744 c_u_x3529_ 1
     x744 c_u_x3542_ 1
     x744 c_u_x3543_ 1
     x744 c_u_x3548_ 1
     x744 c_u_x3549_ 1
     x744 c_u_x3553_ 1
     x744 c_u_x3554_ 1
     x744 c_u_x3557_ 1
     x744 c_u_x3558_ 1
     x744 c_u_x3559_ 1
     x744 c_u_x3560_ 1
     x745 c_e_x2517_ -1
     x745 c_u_x2571_ -1
     x745 c_u_x3501_ 1
     x745 c_u_x3516_ 1
     x745 c_u_x3517_ 1
     x745 c_u_x3521_ 1
     x745 c_u_x3522_ 1
     x745 c_u_x3525_ 1
     x745 c_u_x3526_ 1
     x745 c_u_x3527_ 1
     x745 c_u_x3529_ 1
     x745 c_u_x3542_ 1
     x745 c_u_x3543_ 1
     x745 c_u_x3544_ 1
     x745 c_u_x3548_ 1
     x745 c_u_x3549_ 1
     x745 c_u_x3550_ 1
     x745 c_u_x3553_ 1
     x745 c_u_x3554_ 1
     x745 c_u_x3555_ 1
     x745 c_u_x3557_ 1
     x745 c_u_x3558_ 1
     x745 c_u_x3559_ 1
     x745 c_u_x3560_ 1
     x745 c_u_x3583_ 1
     x746 c_e_x2517_ -1
     x746 c_u_x2588_ -1
     x746 c_u_x3502_ 1
     x746 c_u_x3519_ 1
     x746 c_u_x3520_ 1
     x746 c_u_x3523_ 1
     x746 c_u_x3524_ 1
     x746 c_u_x3528_ 1
     x746 c_u_x3529_ 1
     x746 c_u_x3546_ 1
     x746 c_u_x3547_ 1
     x746 c_u_x3551_ 1
     x746 c_u_x3552_ 1
     x746 c_u_x3556_ 1
     x746 c_u_x3559_ 1
     x746 c_u_x3560_ 1
     x747 c_e_x2517_ -1
     x747 c_u_x2589_ -1
     x747 c_u_x3503_ 1
     x747 c_u_x3520_ 1
     x747 c_u_x3524_ 1
     x747 c_u_x3547_ 1
     x747 c_u_x3552_ 1
     x747 c_u_x3560_ 1
     x748 c_e_x2517_ -1
     x748 c_u_x2590_ -1
     x748 c_u_x3504_ 1
     x748 c_u_x3542_ 1
     x748 c_u_x3548_ 1
     x748 c_u_x3557_ 1
     x749 c_e_x2517_ -1
     x749 c_u_x2591_ -1
     x749 c_u_x3505_ 1
     x749 c_u_x3516_ 1
     x749 c_u_x3521_ 1
     x749 c_u_x3525_ 1
     x749 c_u_x3542_ 1
     x749 c_u_x3543_ 1
     x749 c_u_x3548_ 1
     x749 c_u_x3549_ 1
     x749 c_u_x3553_ 1
     x749 c_u_x3557_ 1
     x749 c_u_x3558_ 1
     x750 c_e_x2517_ -1
     x750 c_u_x2592_ -1
     x750 c_u_x3506_ 1
     x750 c_u_x3516_ 1
     x750 c_u_x3517_ 1
     x750 c_u_x3521_ 1
     x750 c_u_x3522_ 1
     x750 c_u_x3525_ 1
     x750 c_u_x3526_ 1
     x750 c_u_x3529_ 1
     x750 c_u_x3542_ 1
     x750 c_u_x3543_ 1
     x750 c_u_x3544_ 1
     x750 c_u_x3548_ 1
     x750 c_u_x3549_ 1
     x750 c_u_x3550_ 1
     x750 c_u_x3553_ 1
     x750 c_u_x3554_ 1
     x750 c_u_x3557_ 1
     x750 c_u_x3558_ 1
     x750 c_u_x3559_ 1
     x751 c_e_x2517_ -1
     x751 c_u_x2609_ -1
     x751 c_u_x3507_ 1
     x751 c_u_x3518_ 1
     x751 c_u_x3519_ 1
     x751 c_u_x3520_ 1
     x751 c_u_x3523_ 1
     x751 c_u_x3524_ 1
     x751 c_u_x3528_ 1
     x751 c_u_x3545_ 1
     x751 c_u_x3546_ 1
     x751 c_u_x3547_ 1
     x751 c_u_x3551_ 1
     x751 c_u_x3552_ 1
     x751 c_u_x3556_ 1
     x751 c_u_x3560_ 1
     x752 c_e_x2517_ -1
     x752 c_u_x2610_ -1
     x752 c_u_x3508_ 1
     x752 c_u_x3519_ 1
     x752 c_u_x3520_ 1
     x752 c_u_x3524_ 1
     x752 c_u_x3542_ 1
     x752 c_u_x3546_ 1
     x752 c_u_x3547_ 1
     x752 c_u_x3552_ 1
     x753 c_e_x2517_ -1
     x753 c_u_x2611_ -1
     x753 c_u_x3509_ 1
     x753 c_u_x3516_ 1
     x753 c_u_x3520_ 1
     x753 c_u_x3542_ 1
     x753 c_u_x3543_ 1
     x753 c_u_x3547_ 1
     x753 c_u_x3548_ 1
     x754 c_e_x2517_ -1
     x754 c_u_x2612_ -1
     x754 c_u_x3510_ 1
     x754 c_u_x3516_ 1
     x754 c_u_x3517_ 1
     x754 c_u_x3521_ 1
     x754 c_u_x3525_ 1
     x754 c_u_x3542_ 1
     x754 c_u_x3543_ 1
     x754 c_u_x3544_ 1
     x754 c_u_x3548_ 1
     x754 c_u_x3549_ 1
     x754 c_u_x3553_ 1
     x754 c_u_x3557_ 1
     x755 c_e_x2517_ -1
     x755 c_u_x2613_ -1
     x755 c_u_x2770_ -1
     x755 c_u_x3511_ 1
     x755 c_u_x3516_ 1
     x755 c_u_x3517_ 1
     x755 c_u_x3518_ 1
     x755 c_u_x3521_ 1
     x755 c_u_x3522_ 1
     x755 c_u_x3525_ 1
     x755 c_u_x3526_ 1
     x755 c_u_x3542_ 1
     x755 c_u_x3543_ 1
     x755 c_u_x3544_ 1
     x755 c_u_x3545_ 1
     x755 c_u_x3548_ 1
     x755 c_u_x3549_ 1
     x755 c_u_x3550_ 1
     x755 c_u_x3553_ 1
     x755 c_u_x3554_ 1
     x755 c_u_x3557_ 1
     x755 c_u_x3558_ 1
     x756 c_e_x2517_ -1
     x756 c_u_x2633_ -1
     x756 c_u_x3512_ 1
     x756 c_u_x3516_ 1
     x756 c_u_x3517_ 1
     x756 c_u_x3518_ 1
     x756 c_u_x3519_ 1
     x756 c_u_x3520_ 1
     x756 c_u_x3523_ 1
     x756 c_u_x3524_ 1
     x756 c_u_x3542_ 1
     x756 c_u_x3543_ 1
     x756 c_u_x3544_ 1
     x756 c_u_x3545_ 1
     x756 c_u_x3546_ 1
     x756 c_u_x3547_ 1
     x756 c_u_x3548_ 1
     x756 c_u_x3551_ 1
     x756 c_u_x3552_ 1
     x757 c_e_x2517_ -1
     x757 c_u_x2634_ -1
     x757 c_u_x3513_ 1
     x757 c_u_x3516_ 1
     x757 c_u_x3517_ 1
     x757 c_u_x3518_ 1
     x757 c_u_x3519_ 1
     x757 c_u_x3520_ 1
     x757 c_u_x3521_ 1
     x757 c_u_x3524_ 1
     x757 c_u_x3542_ 1
     x757 c_u_x3543_ 1
     x757 c_u_x3544_ 1
     x757 c_u_x3545_ 1
     x757 c_u_x3546_ 1
     x757 c_u_x3547_ 1
     x757 c_u_x3548_ 1
     x757 c_u_x3549_ 1
     x757 c_u_x3552_ 1
     x758 c_e_x2517_ -1
     x758 c_u_x2635_ -1
     x758 c_u_x3514_ 1
     x758 c_u_x3516_ 1
     x758 c_u_x3517_ 1
     x758 c_u_x3518_ 1
     x758 c_u_x3519_ 1
     x758 c_u_x3520_ 1
     x758 c_u_x3521_ 1
     x758 c_u_x3522_ 1
     x758 c_u_x3525_ 1
     x758 c_u_x3542_ 1
     x758 c_u_x3543_ 1
     x758 c_u_x3544_ 1
     x758 c_u_x3545_ 1
     x758 c_u_x3546_ 1
     x758 c_u_x3547_ 1
     x758 c_u_x3548_ 1
     x758 c_u_x3549_ 1
     x758 c_u_x3550_ 1
     x758 c_u_x3553_ 1
     x758 c_u_x3557_ 1
     x759 c_e_x2519_ -1
     x759 c_u_x2567_ -1
     x759 c_u_x3516_ 1
     x759 c_u_x3533_ 1
     x759 c_u_x3534_ 1
     x759 c_u_x3537_ 1
     x759 c_u_x3538_ 1
     x759 c_u_x3540_ 1
     x759 c_u_x3541_ 1
     x760 c_e_x2519_ -1
     x760 c_u_x2568_ -1
     x760 c_u_x3517_ 1
     x760 c_u_x3534_ 1
     x760 c_u_x3538_ 1
     x760 c_u_x3541_ 1
     x761 c_e_x2519_ -1
     x761 c_u_x2569_ -1
     x761 c_u_x3518_ 1
     x762 c_e_x2519_ -1
     x762 c_u_x2570_ -1
     x762 c_u_x3519_ 1
     x762 c_u_x3530_ 1
     x762 c_u_x3535_ 1
     x762 c_u_x3539_ 1
     x763 c_e_x2519_ -1
     x763 c_u_x2571_ -1
     x763 c_u_x3520_ 1
     x763 c_u_x3530_ 1
     x763 c_u_x3531_ 1
     x763 c_u_x3535_ 1
     x763 c_u_x3536_ 1
     x763 c_u_x3539_ 1
     x763 c_u_x3540_ 1
     x764 c_e_x2519_ -1
     x764 c_u_x2588_ -1
     x764 c_u_x3521_ 1
     x764 c_u_x3533_ 1
     x764 c_u_x3534_ 1
     x764 c_u_x3537_ 1
     x764 c_u_x3538_ 1
     x764 c_u_x3541_ 1
     x765 c_e_x2519_ -1
     x765 c_u_x2589_ -1
     x765 c_u_x3522_ 1
     x765 c_u_x3534_ 1
     x765 c_u_x3538_ 1
     x766 c_e_x2519_ -1
     x766 c_u_x2590_ -1
     x767 c_e_x2519_ -1
     x767 c_u_x2591_ -1
     x767 c_u_x3523_ 1
     x767 c_u_x3530_ 1
     x767 c_u_x3535_ 1
     x768 c_e_x2519_ -1
     x768 c_u_x2592_ -1
     x768 c_u_x3524_ 1
     x768 c_u_x3530_ 1
     x768 c_u_x3531_ 1
     x768 c_u_x3535_ 1
     x768 c_u_x3536_ 1
     x768 c_u_x3539_ 1
     x769 c_e_x2519_ -1
     x769 c_u_x2609_ -1
     x769 c_u_x3525_ 1
     x769 c_u_x3532_ 1
     x769 c_u_x3533_ 1
     x769 c_u_x3534_ 1
     x769 c_u_x3537_ 1
     x769 c_u_x3538_ 1
     x769 c_u_x3541_ 1
     x770 c_e_x2519_ -1
     x770 c_u_x2610_ -1
     x770 c_u_x3526_ 1
     x770 c_u_x3533_ 1
     x770 c_u_x3534_ 1
     x770 c_u_x3538_ 1
     x771 c_e_x2519_ -1
     x771 c_u_x2611_ -1
     x771 c_u_x3527_ 1
     x771 c_u_x3530_ 1
     x771 c_u_x3534_ 1
     x772 c_e_x2519_ -1
     x772 c_u_x2612_ -1
     x772 c_u_x3528_ 1
     x772 c_u_x3530_ 1
     x772 c_u_x3531_ 1
     x772 c_u_x3535_ 1
     x773 c_e_x2519_ -1
     x773 c_u_x2634_ -1
     x773 c_u_x3529_ 1
     x773 c_u_x3530_ 1
     x773 c_u_x3531_ 1
     x773 c_u_x3532_ 1
     x773 c_u_x3533_ 1
     x773 c_u_x3534_ 1
     x773 c_u_x3535_ 1
     x773 c_u_x3538_ 1
     x774 c_e_x2521_ -1
     x774 c_u_x2567_ -1
     x774 c_u_x3530_ 1
     x775 c_e_x2521_ -1
     x775 c_u_x2568_ -1
     x775 c_u_x3531_ 1
     x776 c_e_x2521_ -1
     x776 c_u_x2569_ -1
     x776 c_u_x3532_ 1
     x777 c_e_x2521_ -1
     x777 c_u_x2570_ -1
     x777 c_u_x3533_ 1
     x778 c_e_x2521_ -1
     x778 c_u_x2571_ -1
     x778 c_u_x3534_ 1
     x779 c_e_x2521_ -1
     x779 c_u_x2588_ -1
     x779 c_u_x3535_ 1
     x780 c_e_x2521_ -1
     x780 c_u_x2589_ -1
     x780 c_u_x3536_ 1
     x781 c_e_x2521_ -1
     x781 c_u_x2590_ -1
     x782 c_e_x2521_ -1
     x782 c_u_x2591_ -1
     x782 c_u_x3537_ 1
     x783 c_e_x2521_ -1
     x783 c_u_x2592_ -1
     x783 c_u_x3538_ 1
     x784 c_e_x2521_ -1
     x784 c_u_x2610_ -1
     x784 c_u_x3539_ 1
     x785 c_e_x2521_ -1
     x785 c_u_x2611_ -1
     x785 c_u_x3540_ 1
     x786 c_e_x2521_ -1
     x786 c_u_x2612_ -1
     x786 c_u_x3541_ 1
     x787 c_e_x2523_ -1
     x787 c_u_x2566_ -1
     x787 c_u_x3542_ 1
     x787 c_u_x3561_ 1
     x787 c_u_x3567_ 1
     x787 c_u_x3568_ 1
     x787 c_u_x3572_ 1
     x787 c_u_x3573_ 1
     x787 c_u_x3576_ 1
     x787 c_u_x3577_ 1
     x787 c_u_x3578_ 1
     x787 c_u_x3579_ 1
     x787 c_u_x3580_ 1
     x787 c_u_x3581_ 1
     x787 c_u_x3582_ 1
     x788 c_e_x2523_ -1
     x788 c_u_x2567_ -1
     x788 c_u_x3543_ 1
     x788 c_u_x3568_ 1
     x788 c_u_x3573_ 1
     x788 c_u_x3577_ 1
     x788 c_u_x3578_ 1
     x788 c_u_x3579_ 1
     x788 c_u_x3580_ 1
     x788 c_u_x3581_ 1
     x788 c_u_x3582_ 1
     x789 c_e_x2523_ -1
     x789 c_u_x2568_ -1
     x789 c_u_x3544_ 1
     x789 c_u_x3574_ 1
     x789 c_u_x3578_ 1
     x789 c_u_x3579_ 1
     x789 c_u_x3580_ 1
     x789 c_u_x3581_ 1
     x789 c_u_x3582_ 1
     x790 c_e_x2523_ -1
     x790 c_u_x2569_ -1
     x790 c_u_x3545_ 1
     x790 c_u_x3564_ 1
     x790 c_u_x3569_ 1
     x790 c_u_x3574_ 1
     x790 c_u_x3575_ 1
     x790 c_u_x3579_ 1
     x790 c_u_x3580_ 1
     x790 c_u_x3581_ 1
     x790 c_u_x3582_ 1
     x791 c_e_x2523_ -1
     x791 c_u_x2570_ -1
     x791 c_u_x3546_ 1
     x791 c_u_x3564_ 1
     x791 c_u_x3565_ 1
     x791 c_u_x3569_ 1
     x791 c_u_x3570_ 1
     x791 c_u_x3574_ 1
     x791 c_u_x3575_ 1
     x791 c_u_x3576_ 1
     x791 c_u_x3579_ 1
     x791 c_u_x3580_ 1
     x791 c_u_x3581_ 1
     x791 c_u_x3582_ 1
     x792 c_e_x2523_ -1
     x792 c_u_x2571_ -1
     x792 c_u_x3547_ 1
     x792 c_u_x3564_ 1
     x792 c_u_x3565_ 1
     x792 c_u_x3566_ 1
     x792 c_u_x3569_ 1
     x792 c_u_x3570_ 1
     x792 c_u_x3571_ 1
     x792 c_u_x3574_ 1
     x792 c_u_x3575_ 1
     x792 c_u_x3576_ 1
     x792 c_u_x3577_ 1
     x792 c_u_x3579_ 1
     x792 c_u_x3580_ 1
     x792 c_u_x3581_ 1
     x792 c_u_x3582_ 1
     x792 c_u_x3604_ 1
     x792 c_u_x3605_ 1
     x792 c_u_x3606_ 1
     x792 c_u_x3607_ 1
     x793 c_e_x2523_ -1
     x793 c_u_x2587_ -1
     x793 c_u_x3548_ 1
     x793 c_u_x3562_ 1
     x793 c_u_x3567_ 1
     x793 c_u_x3568_ 1
     x793 c_u_x3572_ 1
     x793 c_u_x3573_ 1
     x793 c_u_x3577_ 1
     x793 c_u_x3578_ 1
     x793 c_u_x3581_ 1
     x793 c_u_x3582_ 1
     x794 c_e_x2523_ -1
     x794 c_u_x2588_ -1
     x794 c_u_x3549_ 1
     x794 c_u_x3568_ 1
     x794 c_u_x3573_ 1
     x794 c_u_x3578_ 1
     x794 c_u_x3582_ 1
     x795 c_e_x2523_ -1
     x795 c_u_x2589_ -1
     x795 c_u_x3550_ 1
     x795 c_u_x3579_ 1
     x796 c_e_x2523_ -1
     x796 c_u_x2590_ -1
     x796 c_u_x3564_ 1
     x796 c_u_x3569_ 1
     x796 c_u_x3574_ 1
     x796 c_u_x3579_ 1
     x796 c_u_x3580_ 1
     x797 c_e_x2523_ -1
     x797 c_u_x2591_ -1
     x797 c_u_x3551_ 1
     x797 c_u_x3564_ 1
     x797 c_u_x3565_ 1
     x797 c_u_x3569_ 1
     x797 c_u_x3570_ 1
     x797 c_u_x3574_ 1
     x797 c_u_x3575_ 1
     x797 c_u_x3579_ 1
     x797 c_u_x3580_ 1
     x797 c_u_x3581_ 1
     x798 c_e_x2523_ -1
     x798 c_u_x2592_ -1
     x798 c_u_x3552_ 1
     x798 c_u_x3564_ 1
     x798 c_u_x3565_ 1
     x798 c_u_x3566_ 1
     x798 c_u_x3569_ 1
     x798 c_u_x3570_ 1
     x798 c_u_x3571_ 1
     x798 c_u_x3574_ 1
     x798 c_u_x3575_ 1
     x798 c_u_x3576_ 1
     x798 c_u_x3579_ 1
     x798 c_u_x3580_ 1
     x798 c_u_x3581_ 1
     x798 c_u_x3582_ 1
     x798 c_u_x3604_ 1
     x798 c_u_x3605_ 1
     x799 c_e_x2523_ -1
     x799 c_u_x2609_ -1
     x799 c_u_x3553_ 1
     x799 c_u_x3567_ 1
     x799 c_u_x3568_ 1
     x799 c_u_x3573_ 1
     x799 c_u_x3578_ 1
     x800 c_e_x2523_ -1
     x800 c_u_x2610_ -1
     x800 c_u_x3554_ 1
     x800 c_u_x3564_ 1
     x800 c_u_x3568_ 1
     x801 c_e_x2523_ -1
     x801 c_u_x2611_ -1
     x801 c_u_x3555_ 1
     x801 c_u_x3564_ 1
     x801 c_u_x3565_ 1
     x801 c_u_x3569_ 1
     x801 c_u_x3574_ 1
     x801 c_u_x3579_ 1
     x802 c_e_x2523_ -1
     x802 c_u_x2612_ -1
     x802 c_u_x3556_ 1
     x802 c_u_x3564_ 1
     x802 c_u_x3565_ 1
     x802 c_u_x3566_ 1
     x802 c_u_x3569_ 1
     x802 c_u_x3570_ 1
     x802 c_u_x3574_ 1
     x802 c_u_x3575_ 1
     x802 c_u_x3579_ 1
     x802 c_u_x3580_ 1
     x803 c_e_x2523_ -1
     x803 c_u_x2631_ -1
     x803 c_u_x3557_ 1
     x803 c_u_x3563_ 1
     x803 c_u_x3564_ 1
     x803 c_u_x3565_ 1
     x803 c_u_x3566_ 1
     x803 c_u_x3567_ 1
     x803 c_u_x3568_ 1
     x803 c_u_x3572_ 1
     x803 c_u_x3573_ 1
     x803 c_u_x3578_ 1
     x804 c_e_x2523_ -1
     x804 c_u_x2633_ -1
     x804 c_u_x3558_ 1
     x804 c_u_x3564_ 1
     x804 c_u_x3565_ 1
     x804 c_u_x3566_ 1
     x804 c_u_x3567_ 1
     x804 c_u_x3568_ 1
     x804 c_u_x3569_ 1
     x804 c_u_x3573_ 1
     x805 c_e_x2523_ -1
     x805 c_u_x2634_ -1
     x805 c_u_x3559_ 1
     x805 c_u_x3564_ 1
     x805 c_u_x3565_ 1
     x805 c_u_x3566_ 1
     x805 c_u_x3567_ 1
     x805 c_u_x3568_ 1
     x805 c_u_x3569_ 1
     x805 c_u_x3570_ 1
     x805 c_u_x3574_ 1
     x805 c_u_x3579_ 1
     x806 c_e_x2523_ -1
     x806 c_u_x2635_ -1
     x806 c_u_x3560_ 1
     x806 c_u_x3564_ 1
     x806 c_u_x3565_ 1
     x806 c_u_x3566_ 1
     x806 c_u_x3567_ 1
     x806 c_u_x3568_ 1
     x806 c_u_x3569_ 1
     x806 c_u_x3570_ 1
     x806 c_u_x3571_ 1
     x806 c_u_x3574_ 1
     x806 c_u_x3575_ 1
     x806 c_u_x3579_ 1
     x806 c_u_x3580_ 1
     x807 c_e_x2525_ -1
     x807 c_u_x2566_ -1
     x807 c_u_x3564_ 1
     x807 c_u_x3587_ 1
     x807 c_u_x3592_ 1
     x807 c_u_x3596_ 1
     x807 c_u_x3597_ 1
     x807 c_u_x3598_ 1
     x807 c_u_x3599_ 1
     x807 c_u_x3600_ 1
     x807 c_u_x3601_ 1
     x807 c_u_x3602_ 1
     x807 c_u_x3603_ 1
     x808 c_e_x2525_ -1
     x808 c_u_x2567_ -1
     x808 c_u_x3565_ 1
     x808 c_u_x3593_ 1
     x808 c_u_x3597_ 1
     x808 c_u_x3598_ 1
     x808 c_u_x3599_ 1
     x808 c_u_x3600_ 1
     x808 c_u_x3601_ 1
     x808 c_u_x3602_ 1
     x808 c_u_x3603_ 1
     x809 c_e_x2525_ -1
     x809 c_u_x2568_ -1
     x809 c_u_x3566_ 1
     x809 c_u_x3588_ 1
     x809 c_u_x3593_ 1
     x809 c_u_x3594_ 1
     x809 c_u_x3598_ 1
     x809 c_u_x3599_ 1
     x809 c_u_x3600_ 1
     x809 c_u_x3601_ 1
     x809 c_u_x3602_ 1
     x809 c_u_x3603_ 1
     x810 c_e_x2525_ -1
     x810 c_u_x2569_ -1
     x810 c_u_x3567_ 1
     x810 c_u_x3584_ 1
     x810 c_u_x3588_ 1
     x810 c_u_x3589_ 1
     x810 c_u_x3593_ 1
     x810 c_u_x3594_ 1
     x810 c_u_x3595_ 1
     x810 c_u_x3598_ 1
     x810 c_u_x3599_ 1
     x810 c_u_x3600_ 1
     x810 c_u_x3601_ 1
     x810 c_u_x3602_ 1
     x810 c_u_x3603_ 1
     x811 c_e_x2525_ -1
     x811 c_u_x2570_ -1
     x811 c_u_x3568_ 1
     x811 c_u_x3584_ 1
     x811 c_u_x3585_ 1
     x811 c_u_x3588_ 1
     x811 c_u_x3589_ 1
     x811 c_u_x3590_ 1
     x811 c_u_x3593_ 1
     x811 c_u_x3594_ 1
     x811 c_u_x3595_ 1
     x811 c_u_x3596_ 1
     x811 c_u_x3598_ 1
     x811 c_u_x3599_ 1
     x811 c_u_x3600_ 1
     x811 c_u_x3601_ 1
     x811 c_u_x3602_ 1
     x811 c_u_x3603_ 1
     x811 c_u_x3630_ 1
     x811 c_u_x3631_ 1
     x812 c_e_x2525_ -1
     x812 c_u_x2587_ -1
     x812 c_u_x3569_ 1
     x812 c_u_x3587_ 1
     x812 c_u_x3592_ 1
     x812 c_u_x3597_ 1
     x812 c_u_x3600_ 1
     x812 c_u_x3601_ 1
     x812 c_u_x3602_ 1
     x812 c_u_x3603_ 1
     x813 c_e_x2525_ -1
     x813 c_u_x2588_ -1
     x813 c_u_x3570_ 1
     x813 c_u_x3601_ 1
     x813 c_u_x3602_ 1
     x813 c_u_x3603_ 1
     x814 c_e_x2525_ -1
     x814 c_u_x2589_ -1
     x814 c_u_x3571_ 1
     x814 c_u_x3588_ 1
     x814 c_u_x3593_ 1
     x814 c_u_x3598_ 1
     x814 c_u_x3602_ 1
     x814 c_u_x3603_ 1
     x815 c_e_x2525_ -1
     x815 c_u_x2590_ -1
     x815 c_u_x3572_ 1
     x815 c_u_x3584_ 1
     x815 c_u_x3588_ 1
     x815 c_u_x3589_ 1
     x815 c_u_x3593_ 1
     x815 c_u_x3594_ 1
     x815 c_u_x3598_ 1
     x815 c_u_x3599_ 1
     x815 c_u_x3602_ 1
     x815 c_u_x3603_ 1
     x816 c_e_x2525_ -1
     x816 c_u_x2591_ -1
     x816 c_u_x3573_ 1
     x816 c_u_x3584_ 1
     x816 c_u_x3585_ 1
     x816 c_u_x3588_ 1
     x816 c_u_x3589_ 1
     x816 c_u_x3590_ 1
     x816 c_u_x3593_ 1
     x816 c_u_x3594_ 1
     x816 c_u_x3595_ 1
     x816 c_u_x3598_ 1
     x816 c_u_x3599_ 1
     x816 c_u_x3600_ 1
     x816 c_u_x3602_ 1
     x816 c_u_x3603_ 1
     x817 c_e_x2525_ -1
     x817 c_u_x2608_ -1
     x817 c_u_x3574_ 1
     x817 c_u_x3586_ 1
     x817 c_u_x3587_ 1
     x817 c_u_x3592_ 1
     x817 c_u_x3597_ 1
     x817 c_u_x3601_ 1
     x817 c_u_x3603_ 1
     x818 c_e_x2525_ -1
     x818 c_u_x2609_ -1
     x818 c_u_x3575_ 1
     x818 c_u_x3587_ 1
     x819 c_e_x2525_ -1
     x819 c_u_x2610_ -1
     x819 c_u_x3576_ 1
     x819 c_u_x3584_ 1
     x819 c_u_x3588_ 1
     x819 c_u_x3593_ 1
     x820 c_e_x2525_ -1
     x820 c_u_x2611_ -1
     x820 c_u_x3577_ 1
     x820 c_u_x3584_ 1
     x820 c_u_x3585_ 1
     x820 c_u_x3588_ 1
     x820 c_u_x3589_ 1
     x820 c_u_x3593_ 1
     x820 c_u_x3594_ 1
     x820 c_u_x3598_ 1
     x820 c_u_x3602_ 1
     x821 c_e_x2525_ -1
     x821 c_u_x2612_ -1
     x821 c_u_x3578_ 1
     x821 c_u_x3584_ 1
     x821 c_u_x3585_ 1
     x821 c_u_x3586_ 1
     x821 c_u_x3588_ 1
     x821 c_u_x3589_ 1
     x821 c_u_x3590_ 1
     x821 c_u_x3593_ 1
     x821 c_u_x3594_ 1
     x821 c_u_x3595_ 1
     x821 c_u_x3598_ 1
     x821 c_u_x3599_ 1
     x821 c_u_x3602_ 1
     x821 c_u_x3603_ 1
     x822 c_e_x2525_ -1
     x822 c_u_x2629_ -1
     x822 c_u_x3579_ 1
     x822 c_u_x3583_ 1
     x822 c_u_x3584_ 1
     x822 c_u_x3585_ 1
     x822 c_u_x3586_ 1
     x822 c_u_x3587_ 1
     x822 c_u_x3591_ 1
     x822 c_u_x3592_ 1
     x822 c_u_x3597_ 1
     x822 c_u_x3601_ 1
     x823 c_e_x2525_ -1
     x823 c_u_x2631_ -1
     x823 c_u_x3580_ 1
     x823 c_u_x3584_ 1
     x823 c_u_x3585_ 1
     x823 c_u_x3586_ 1
     x823 c_u_x3587_ 1
     x823 c_u_x3588_ 1
     x823 c_u_x3592_ 1
     x824 c_e_x2525_ -1
     x824 c_u_x2633_ -1
     x824 c_u_x3581_ 1
     x824 c_u_x3584_ 1
     x824 c_u_x3585_ 1
     x824 c_u_x3586_ 1
     x824 c_u_x3587_ 1
     x824 c_u_x3588_ 1
     x824 c_u_x3589_ 1
     x824 c_u_x3593_ 1
     x825 c_e_x2525_ -1
     x825 c_u_x2634_ -1
     x825 c_u_x3582_ 1
     x825 c_u_x3584_ 1
     x825 c_u_x3585_ 1
     x825 c_u_x3586_ 1
     x825 c_u_x3587_ 1
     x825 c_u_x3588_ 1
     x825 c_u_x3589_ 1
     x825 c_u_x3590_ 1
     x825 c_u_x3593_ 1
     x825 c_u_x3594_ 1
     x825 c_u_x3598_ 1
     x826 c_e_x2527_ -1
     x826 c_u_x2566_ -1
     x826 c_u_x3584_ 1
     x826 c_u_x3616_ 1
     x826 c_u_x3620_ 1
     x826 c_u_x3621_ 1
     x826 c_u_x3622_ 1
     x826 c_u_x3623_ 1
     x826 c_u_x3624_ 1
     x826 c_u_x3625_ 1
     x826 c_u_x3626_ 1
     x826 c_u_x3627_ 1
     x826 c_u_x3628_ 1
     x826 c_u_x3629_ 1
     x827 c_e_x2527_ -1
     x827 c_u_x2567_ -1
     x827 c_u_x3585_ 1
     x827 c_u_x3617_ 1
     x827 c_u_x3621_ 1
     x827 c_u_x3622_ 1
     x827 c_u_x3623_ 1
     x827 c_u_x3624_ 1
     x827 c_u_x3625_ 1
     x827 c_u_x3626_ 1
     x827 c_u_x3627_ 1
     x827 c_u_x3628_ 1
     x827 c_u_x3629_ 1
     x828 c_e_x2527_ -1
     x828 c_u_x2568_ -1
     x828 c_u_x3586_ 1
     x828 c_u_x3608_ 1
     x828 c_u_x3612_ 1
     x828 c_u_x3617_ 1
     x828 c_u_x3618_ 1
     x828 c_u_x3622_ 1
     x828 c_u_x3623_ 1
     x828 c_u_x3624_ 1
     x828 c_u_x3625_ 1
     x828 c_u_x3626_ 1
     x828 c_u_x3627_ 1
     x828 c_u_x3628_ 1
     x828 c_u_x3629_ 1
     x829 c_e_x2527_ -1
     x829 c_u_x2569_ -1
     x829 c_u_x3587_ 1
     x829 c_u_x3608_ 1
     x829 c_u_x3609_ 1
     x829 c_u_x3612_ 1
     x829 c_u_x3613_ 1
     x829 c_u_x3617_ 1
     x829 c_u_x3618_ 1
     x829 c_u_x3619_ 1
     x829 c_u_x3622_ 1
     x829 c_u_x3623_ 1
     x829 c_u_x3624_ 1
     x829 c_u_x3625_ 1
     x829 c_u_x3626_ 1
     x829 c_u_x3627_ 1
     x829 c_u_x3628_ 1
     x829 c_u_x3629_ 1
     x829 c_u_x3654_ 1
     x829 c_u_x3655_ 1
     x830 c_e_x2527_ -1
     x830 c_u_x2586_ -1
     x830 c_u_x3588_ 1
     x830 c_u_x3604_ 1
     x830 c_u_x3611_ 1
     x830 c_u_x3615_ 1
     x830 c_u_x3616_ 1
     x830 c_u_x3620_ 1
     x830 c_u_x3621_ 1
     x830 c_u_x3624_ 1
     x830 c_u_x3625_ 1
     x830 c_u_x3626_ 1
     x830 c_u_x3627_ 1
     x830 c_u_x3628_ 1
     x830 c_u_x3629_ 1
     x831 c_e_x2527_ -1
     x831 c_u_x2587_ -1
     x831 c_u_x3589_ 1
     x831 c_u_x3616_ 1
     x831 c_u_x3621_ 1
     x831 c_u_x3625_ 1
     x831 c_u_x3626_ 1
     x831 c_u_x3627_ 1
     x831 c_u_x3628_ 1
     x831 c_u_x3629_ 1
     x832 c_e_x2527_ -1
     x832 c_u_x2588_ -1
     x832 c_u_x3590_ 1
     x832 c_u_x3622_ 1
     x832 c_u_x3626_ 1
     x832 c_u_x3627_ 1
     x832 c_u_x3628_ 1
     x832 c_u_x3629_ 1
     x833 c_e_x2527_ -1
     x833 c_u_x2589_ -1
     x833 c_u_x3591_ 1
     x833 c_u_x3608_ 1
     x833 c_u_x3612_ 1
     x833 c_u_x3617_ 1
     x833 c_u_x3622_ 1
     x833 c_u_x3623_ 1
     x833 c_u_x3627_ 1
     x833 c_u_x3628_ 1
     x833 c_u_x3629_ 1
     x834 c_e_x2527_ -1
     x834 c_u_x2590_ -1
     x834 c_u_x3592_ 1
     x834 c_u_x3608_ 1
     x834 c_u_x3609_ 1
     x834 c_u_x3612_ 1
     x834 c_u_x3613_ 1
     x834 c_u_x3617_ 1
     x834 c_u_x3618_ 1
     x834 c_u_x3622_ 1
     x834 c_u_x3623_ 1
     x834 c_u_x3624_ 1
     x834 c_u_x3627_ 1
     x834 c_u_x3628_ 1
     x834 c_u_x3629_ 1
     x835 c_e_x2527_ -1
     x835 c_u_x2607_ -1
     x835 c_u_x3593_ 1
     x835 c_u_x3605_ 1
     x835 c_u_x3610_ 1
     x835 c_u_x3611_ 1
     x835 c_u_x3615_ 1
     x835 c_u_x3616_ 1
     x835 c_u_x3620_ 1
     x835 c_u_x3621_ 1
     x835 c_u_x3625_ 1
     x835 c_u_x3626_ 1
     x835 c_u_x3628_ 1
     x835 c_u_x3629_ 1
     x836 c_e_x2527_ -1
     x836 c_u_x2608_ -1
     x836 c_u_x3594_ 1
     x836 c_u_x3611_ 1
     x836 c_u_x3616_ 1
     x836 c_u_x3621_ 1
     x836 c_u_x3626_ 1
     x836 c_u_x3629_ 1
     x837 c_e_x2527_ -1
     x837 c_u_x2609_ -1
     x837 c_u_x3595_ 1
     x837 c_u_x3608_ 1
     x838 c_e_x2527_ -1
     x838 c_u_x2610_ -1
     x838 c_u_x3596_ 1
     x838 c_u_x3608_ 1
     x838 c_u_x3609_ 1
     x838 c_u_x3612_ 1
     x838 c_u_x3617_ 1
     x838 c_u_x3622_ 1
     x838 c_u_x3627_ 1
     x839 c_e_x2527_ -1
     x839 c_u_x2611_ -1
     x839 c_u_x3597_ 1
     x839 c_u_x3608_ 1
     x839 c_u_x3609_ 1
     x839 c_u_x3610_ 1
     x839 c_u_x3612_ 1
     x839 c_u_x3613_ 1
     x839 c_u_x3617_ 1
     x839 c_u_x3618_ 1
     x839 c_u_x3622_ 1
     x839 c_u_x3623_ 1
     x839 c_u_x3627_ 1
     x839 c_u_x3628_ 1
     x840 c_e_x2527_ -1
     x840 c_u_x2629_ -1
     x840 c_u_x3598_ 1
     x840 c_u_x3606_ 1
     x840 c_u_x3608_ 1
     x840 c_u_x3609_ 1
     x840 c_u_x3610_ 1
     x840 c_u_x3611_ 1
     x840 c_u_x3615_ 1
     x840 c_u_x3616_ 1
     x840 c_u_x3621_ 1
     x840 c_u_x3626_ 1
     x841 c_e_x2527_ -1
     x841 c_u_x2631_ -1
     x841 c_u_x3599_ 1
     x841 c_u_x3608_ 1
     x841 c_u_x3609_ 1
     x841 c_u_x3610_ 1
     x841 c_u_x3611_ 1
     x841 c_u_x3612_ 1
     x841 c_u_x3616_ 1
     x842 c_e_x2527_ -1
     x842 c_u_x2633_ -1
     x842 c_u_x3600_ 1
     x842 c_u_x3608_ 1
     x842 c_u_x3609_ 1
     x842 c_u_x3610_ 1
     x842 c_u_x3611_ 1
     x842 c_u_x3612_ 1
     x842 c_u_x3613_ 1
     x842 c_u_x3617_ 1
     x842 c_u_x3622_ 1
     x843 c_e_x2527_ -1
     x843 c_u_x2634_ -1
     x843 c_u_x3601_ 1
     x843 c_u_x3608_ 1
     x843 c_u_x3609_ 1
     x843 c_u_x3610_ 1
     x843 c_u_x3611_ 1
     x843 c_u_x3612_ 1
     x843 c_u_x3613_ 1
     x843 c_u_x3614_ 1
     x843 c_u_x3617_ 1
     x843 c_u_x3618_ 1
     x843 c_u_x3622_ 1
     x843 c_u_x3623_ 1
     x843 c_u_x3627_ 1
     x844 c_e_x2527_ -1
     x844 c_u_x2646_ -1
     x844 c_u_x3602_ 1
     x844 c_u_x3607_ 1
     x844 c_u_x3608_ 1
     x844 c_u_x3609_ 1
     x844 c_u_x3610_ 1
     x844 c_u_x3611_ 1
     x844 c_u_x3612_ 1
     x844 c_u_x3613_ 1
     x844 c_u_x3614_ 1
     x844 c_u_x3615_ 1
     x844 c_u_x3616_ 1
     x844 c_u_x3617_ 1
     x844 c_u_x3621_ 1
     x845 c_e_x2527_ -1
     x845 c_u_x2648_ -1
     x845 c_u_x3603_ 1
     x845 c_u_x3608_ 1
     x845 c_u_x3609_ 1
     x845 c_u_x3610_ 1
     x845 c_u_x3611_ 1
     x845 c_u_x3612_ 1
     x845 c_u_x3613_ 1
     x845 c_u_x3614_ 1
     x845 c_u_x3615_ 1
     x845 c_u_x3616_ 1
     x845 c_u_x3617_ 1
     x845 c_u_x3618_ 1
     x845 c_u_x3622_ 1
     x846 c_e_x2529_ -1
     x846 c_u_x2565_ -1
     x846 c_u_x3608_ 1
     x846 c_u_x3639_ 1
     x846 c_u_x3643_ 1
     x846 c_u_x3644_ 1
     x846 c_u_x3645_ 1
     x846 c_u_x3646_ 1
     x846 c_u_x3647_ 1
     x846 c_u_x3648_ 1
     x846 c_u_x3649_ 1
     x846 c_u_x3650_ 1
     x846 c_u_x3651_ 1
     x846 c_u_x3652_ 1
     x846 c_u_x3653_ 1
     x847 c_e_x2529_ -1
     x847 c_u_x2566_ -1
     x847 c_u_x3609_ 1
     x847 c_u_x3640_ 1
     x847 c_u_x3644_ 1
     x847 c_u_x3645_ 1
     x847 c_u_x3646_ 1
     x847 c_u_x3647_ 1
     x847 c_u_x3648_ 1
     x847 c_u_x3649_ 1
     x847 c_u_x3650_ 1
     x847 c_u_x3651_ 1
     x847 c_u_x3652_ 1
     x847 c_u_x3653_ 1
     x848 c_e_x2529_ -1
     x848 c_u_x2567_ -1
     x848 c_u_x3610_ 1
     x848 c_u_x3635_ 1
     x848 c_u_x3640_ 1
     x848 c_u_x3641_ 1
     x848 c_u_x3645_ 1
     x848 c_u_x3646_ 1
     x848 c_u_x3647_ 1
     x848 c_u_x3648_ 1
     x848 c_u_x3649_ 1
     x848 c_u_x3650_ 1
     x848 c_u_x3651_ 1
     x848 c_u_x3652_ 1
     x848 c_u_x3653_ 1
     x849 c_e_x2529_ -1
     x849 c_u_x2568_ -1
     x849 c_u_x3611_ 1
     x849 c_u_x3632_ 1
     x849 c_u_x3635_ 1
     x849 c_u_x3636_ 1
     x849 c_u_x3640_ 1
     x849 c_u_x3641_ 1
     x849 c_u_x3642_ 1
     x849 c_u_x3645_ 1
     x849 c_u_x3646_ 1
     x849 c_u_x3647_ 1
     x849 c_u_x3648_ 1
     x849 c_u_x3649_ 1
     x849 c_u_x3650_ 1
     x849 c_u_x3651_ 1
     x849 c_u_x3652_ 1
     x849 c_u_x3653_ 1
     x850 c_e_x2529_ -1
     x850 c_u_x2586_ -1
     x850 c_u_x3612_ 1
     x850 c_u_x3639_ 1
     x850 c_u_x3644_ 1
     x850 c_u_x3648_ 1
     x850 c_u_x3649_ 1
     x850 c_u_x3650_ 1
     x850 c_u_x3651_ 1
     x850 c_u_x3652_ 1
     x850 c_u_x3653_ 1
     x851 c_e_x2529_ -1
     x851 c_u_x2587_ -1
     x851 c_u_x3613_ 1
     x851 c_u_x3645_ 1
     x851 c_u_x3649_ 1
     x851 c_u_x3650_ 1
     x851 c_u_x3651_ 1
     x851 c_u_x3652_ 1
     x851 c_u_x3653_ 1
     x852 c_e_x2529_ -1
     x852 c_u_x2588_ -1
     x852 c_u_x3614_ 1
     x852 c_u_x3635_ 1
     x852 c_u_x3640_ 1
     x852 c_u_x3645_ 1
     x852 c_u_x3646_ 1
     x852 c_u_x3650_ 1
     x852 c_u_x3651_ 1
     x852 c_u_x3652_ 1
     x852 c_u_x3653_ 1
     x853 c_e_x2529_ -1
     x853 c_u_x2589_ -1
     x853 c_u_x3615_ 1
     x853 c_u_x3632_ 1
     x853 c_u_x3635_ 1
     x853 c_u_x3636_ 1
     x853 c_u_x3640_ 1
     x853 c_u_x3641_ 1
     x853 c_u_x3645_ 1
     x853 c_u_x3646_ 1
     x853 c_u_x3647_ 1
     x853 c_u_x3650_ 1
     x853 c_u_x3651_ 1
     x853 c_u_x3652_ 1
     x853 c_u_x3653_ 1
     x854 c_e_x2529_ -1
     x854 c_u_x2590_ -1
     x854 c_u_x3616_ 1
     x854 c_u_x3632_ 1
     x854 c_u_x3633_ 1
     x854 c_u_x3635_ 1
     x854 c_u_x3636_ 1
     x854 c_u_x3637_ 1
     x854 c_u_x3640_ 1
     x854 c_u_x3641_ 1
     x854 c_u_x3642_ 1
     x854 c_u_x3645_ 1
     x854 c_u_x3646_ 1
     x854 c_u_x3647_ 1
     x854 c_u_x3648_ 1
     x854 c_u_x3650_ 1
     x854 c_u_x3651_ 1
     x854 c_u_x3652_ 1
     x854 c_u_x3653_ 1
     x855 c_e_x2529_ -1
     x855 c_u_x2607_ -1
     x855 c_u_x3617_ 1
     x855 c_u_x3634_ 1
     x855 c_u_x3639_ 1
     x855 c_u_x3644_ 1
     x855 c_u_x3649_ 1
     x855 c_u_x3652_ 1
     x855 c_u_x3653_ 1
     x856 c_e_x2529_ -1
     x856 c_u_x2608_ -1
     x856 c_u_x3618_ 1
     x856 c_u_x3653_ 1
     x857 c_e_x2529_ -1
     x857 c_u_x2609_ -1
     x857 c_u_x3619_ 1
     x857 c_u_x3632_ 1
     x857 c_u_x3635_ 1
     x857 c_u_x3640_ 1
     x857 c_u_x3645_ 1
     x857 c_u_x3650_ 1
     x858 c_e_x2529_ -1
     x858 c_u_x2610_ -1
     x858 c_u_x3620_ 1
     x858 c_u_x3632_ 1
     x858 c_u_x3633_ 1
     x858 c_u_x3635_ 1
     x858 c_u_x3636_ 1
     x858 c_u_x3640_ 1
     x858 c_u_x3641_ 1
     x858 c_u_x3645_ 1
     x858 c_u_x3646_ 1
     x858 c_u_x3650_ 1
     x858 c_u_x3651_ 1
     x859 c_e_x2529_ -1
     x859 c_u_x2611_ -1
     x859 c_u_x3621_ 1
     x859 c_u_x3632_ 1
     x859 c_u_x3633_ 1
     x859 c_u_x3634_ 1
     x859 c_u_x3635_ 1
     x859 c_u_x3636_ 1
     x859 c_u_x3637_ 1
     x859 c_u_x3640_ 1
     x859 c_u_x3641_ 1
     x859 c_u_x3642_ 1
     x859 c_u_x3645_ 1
     x859 c_u_x3646_ 1
     x859 c_u_x3647_ 1
     x859 c_u_x3650_ 1
     x859 c_u_x3651_ 1
     x859 c_u_x3652_ 1
     x860 c_e_x2529_ -1
     x860 c_u_x2627_ -1
     x860 c_u_x3622_ 1
     x860 c_u_x3630_ 1
     x860 c_u_x3632_ 1
     x860 c_u_x3633_ 1
     x860 c_u_x3634_ 1
     x860 c_u_x3638_ 1
     x860 c_u_x3639_ 1
     x860 c_u_x3644_ 1
     x860 c_u_x3649_ 1
     x860 c_u_x3653_ 1
     x861 c_e_x2529_ -1
     x861 c_u_x2629_ -1
     x861 c_u_x3623_ 1
     x861 c_u_x3632_ 1
     x861 c_u_x3633_ 1
     x861 c_u_x3634_ 1
     x861 c_u_x3635_ 1
     x861 c_u_x3639_ 1
     x862 c_e_x2529_ -1
     x862 c_u_x2631_ -1
     x862 c_u_x3624_ 1
     x862 c_u_x3632_ 1
     x862 c_u_x3633_ 1
     x862 c_u_x3634_ 1
     x862 c_u_x3635_ 1
     x862 c_u_x3636_ 1
     x862 c_u_x3640_ 1
     x862 c_u_x3645_ 1
     x863 c_e_x2529_ -1
     x863 c_u_x2633_ -1
     x863 c_u_x3625_ 1
     x863 c_u_x3632_ 1
     x863 c_u_x3633_ 1
     x863 c_u_x3634_ 1
     x863 c_u_x3635_ 1
     x863 c_u_x3636_ 1
     x863 c_u_x3637_ 1
     x863 c_u_x3640_ 1
     x863 c_u_x3641_ 1
     x863 c_u_x3645_ 1
     x863 c_u_x3646_ 1
     x863 c_u_x3650_ 1
     x864 c_e_x2529_ -1
     x864 c_u_x2634_ -1
     x864 c_u_x3626_ 1
     x864 c_u_x3632_ 1
     x864 c_u_x3633_ 1
     x864 c_u_x3634_ 1
     x864 c_u_x3635_ 1
     x864 c_u_x3636_ 1
     x864 c_u_x3637_ 1
     x864 c_u_x3638_ 1
     x864 c_u_x3640_ 1
     x864 c_u_x3641_ 1
     x864 c_u_x3642_ 1
     x864 c_u_x3645_ 1
     x864 c_u_x3646_ 1
     x864 c_u_x3647_ 1
     x864 c_u_x3650_ 1
     x864 c_u_x3651_ 1
     x865 c_e_x2529_ -1
     x865 c_u_x2644_ -1
     x865 c_u_x3627_ 1
     x865 c_u_x3631_ 1
     x865 c_u_x3632_ 1
     x865 c_u_x3633_ 1
     x865 c_u_x3634_ 1
     x865 c_u_x3635_ 1
     x865 c_u_x3636_ 1
     x865 c_u_x3637_ 1
     x865 c_u_x3638_ 1
     x865 c_u_x3639_ 1
     x865 c_u_x3640_ 1
     x865 c_u_x3644_ 1
     x866 c_e_x2529_ -1
     x866 c_u_x2646_ -1
     x866 c_u_x3628_ 1
     x866 c_u_x3632_ 1
     x866 c_u_x3633_ 1
     x866 c_u_x3634_ 1
     x866 c_u_x3635_ 1
     x866 c_u_x3636_ 1
     x866 c_u_x3637_ 1
     x866 c_u_x3638_ 1
     x866 c_u_x3639_ 1
     x866 c_u_x3640_ 1
     x866 c_u_x3641_ 1
     x866 c_u_x3645_ 1
     x867 c_e_x2529_ -1
     x867 c_u_x2648_ -1
     x867 c_u_x3629_ 1
     x867 c_u_x3632_ 1
     x867 c_u_x3633_ 1
     x867 c_u_x3634_ 1
     x867 c_u_x3635_ 1
     x867 c_u_x3636_ 1
     x867 c_u_x3637_ 1
     x867 c_u_x3638_ 1
     x867 c_u_x3639_ 1
     x867 c_u_x3640_ 1
     x867 c_u_x3641_ 1
     x867 c_u_x3642_ 1
     x867 c_u_x3645_ 1
     x867 c_u_x3646_ 1
     x867 c_u_x3650_ 1
     x868 c_e_x2531_ -1
     x868 c_u_x2565_ -1
     x868 c_u_x3632_ 1
     x869 c_e_x2531_ -1
     x869 c_u_x2566_ -1
     x869 c_u_x3633_ 1
     x870 c_e_x2531_ -1
     x870 c_u_x2567_ -1
     x870 c_u_x3634_ 1
     x871 c_e_x2531_ -1
     x871 c_u_x2585_ -1
     x871 c_u_x3635_ 1
     x872 c_e_x2531_ -1
     x872 c_u_x2586_ -1
     x872 c_u_x3636_ 1
     x873 c_e_x2531_ -1
     x873 c_u_x2587_ -1
     x873 c_u_x3637_ 1
     x874 c_e_x2531_ -1
     x874 c_u_x2588_ -1
     x874 c_u_x3638_ 1
     x875 c_e_x2531_ -1
     x875 c_u_x2589_ -1
     x875 c_u_x3639_ 1
     x876 c_e_x2531_ -1
     x876 c_u_x2606_ -1
     x876 c_u_x3640_ 1
     x877 c_e_x2531_ -1
     x877 c_u_x2607_ -1
     x877 c_u_x3641_ 1
     x878 c_e_x2531_ -1
     x878 c_u_x2608_ -1
     x878 c_u_x3642_ 1
     x879 c_e_x2531_ -1
     x879 c_u_x2609_ -1
     x879 c_u_x3643_ 1
     x880 c_e_x2531_ -1
     x880 c_u_x2610_ -1
     x880 c_u_x3644_ 1
     x881 c_e_x2531_ -1
     x881 c_u_x2625_ -1
     x881 c_u_x3645_ 1
     x881 c_u_x3654_ 1
     x882 c_e_x2531_ -1
     x882 c_u_x2627_ -1
     x882 c_u_x3646_ 1
     x883 c_e_x2531_ -1
     x883 c_u_x2629_ -1
     x883 c_u_x3647_ 1
     x884 c_e_x2531_ -1
     x884 c_u_x2631_ -1
     x884 c_u_x3648_ 1
     x885 c_e_x2531_ -1
     x885 c_u_x2633_ -1
     x885 c_u_x3649_ 1
     x886 c_e_x2531_ -1
     x886 c_u_x2642_ -1
     x886 c_u_x3650_ 1
     x886 c_u_x3655_ 1
     x887 c_e_x2531_ -1
     x887 c_u_x2644_ -1
     x887 c_u_x3651_ 1
     x888 c_e_x2531_ -1
     x888 c_u_x2646_ -1
     x888 c_u_x3652_ 1
     x889 c_e_x2531_ -1
     x889 c_u_x2648_ -1
     x889 c_u_x3653_ 1
     x890 c_e_x2533_ -1
     x890 c_u_x2571_ -1
     x890 c_u_x3656_ 1
     x890 c_u_x3690_ 1
     x890 c_u_x3691_ 1
     x890 c_u_x3692_ 1
     x890 c_u_x3693_ 1
     x890 c_u_x3694_ 1
     x890 c_u_x3695_ 1
     x890 c_u_x3696_ 1
     x890 c_u_x3697_ 1
     x890 c_u_x3698_ 1
     x890 c_u_x3699_ 1
     x890 c_u_x3700_ 1
     x890 c_u_x3701_ 1
     x890 c_u_x3702_ 1
     x890 c_u_x3703_ 1
     x890 c_u_x3704_ 1
     x890 c_u_x3705_ 1
     x890 c_u_x3706_ 1
     x890 c_u_x3731_ 1
     x890 c_u_x3732_ 1
     x891 c_e_x2533_ -1
     x891 c_u_x2572_ -1
     x891 c_u_x3657_ 1
     x891 c_u_x3687_ 1
     x891 c_u_x3691_ 1
     x891 c_u_x3692_ 1
     x891 c_u_x3693_ 1
     x891 c_u_x3694_ 1
     x891 c_u_x3695_ 1
     x891 c_u_x3696_ 1
     x891 c_u_x3697_ 1
     x891 c_u_x3698_ 1
     x891 c_u_x3699_ 1
     x891 c_u_x3700_ 1
     x891 c_u_x3701_ 1
     x891 c_u_x3702_ 1
     x891 c_u_x3703_ 1
     x891 c_u_x3704_ 1
     x891 c_u_x3705_ 1
     x891 c_u_x3706_ 1
     x891 c_u_x3731_ 1
     x891 c_u_x3732_ 1
     x892 c_e_x2533_ -1
     x892 c_u_x2591_ -1
     x892 c_u_x3658_ 1
     x892 c_u_x3686_ 1
     x892 c_u_x3690_ 1
     x892 c_u_x3694_ 1
     x892 c_u_x3695_ 1
     x892 c_u_x3696_ 1
     x892 c_u_x3697_ 1
     x892 c_u_x3698_ 1
     x892 c_u_x3699_ 1
     x892 c_u_x3700_ 1
     x892 c_u_x3701_ 1
     x892 c_u_x3702_ 1
     x892 c_u_x3703_ 1
     x892 c_u_x3704_ 1
     x892 c_u_x3705_ 1
     x892 c_u_x3706_ 1
     x893 c_e_x2533_ -1
     x893 c_u_x2592_ -1
     x893 c_u_x3659_ 1
     x893 c_u_x3691_ 1
     x893 c_u_x3695_ 1
     x893 c_u_x3696_ 1
     x893 c_u_x3697_ 1
     x893 c_u_x3698_ 1
     x893 c_u_x3699_ 1
     x893 c_u_x3700_ 1
     x893 c_u_x3701_ 1
     x893 c_u_x3702_ 1
     x893 c_u_x3703_ 1
     x893 c_u_x3704_ 1
     x893 c_u_x3705_ 1
     x893 c_u_x3706_ 1
     x894 c_e_x2533_ -1
     x894 c_u_x2593_ -1
     x894 c_u_x3660_ 1
     x894 c_u_x3691_ 1
     x894 c_u_x3692_ 1
     x894 c_u_x3696_ 1
     x894 c_u_x3697_ 1
     x894 c_u_x3698_ 1
     x894 c_u_x3699_ 1
     x894 c_u_x3700_ 1
     x894 c_u_x3701_ 1
     x894 c_u_x3702_ 1
     x894 c_u_x3703_ 1
     x894 c_u_x3704_ 1
     x894 c_u_x3705_ 1
     x894 c_u_x3706_ 1
     x895 c_e_x2533_ -1
     x895 c_u_x2594_ -1
     x895 c_u_x3661_ 1
     x895 c_u_x3683_ 1
     x895 c_u_x3687_ 1
     x895 c_u_x3691_ 1
     x895 c_u_x3692_ 1
     x895 c_u_x3693_ 1
     x895 c_u_x3697_ 1
     x895 c_u_x3698_ 1
     x895 c_u_x3699_ 1
     x895 c_u_x3700_ 1
     x895 c_u_x3701_ 1
     x895 c_u_x3702_ 1
     x895 c_u_x3703_ 1
     x895 c_u_x3704_ 1
     x895 c_u_x3705_ 1
     x895 c_u_x3706_ 1
     x896 c_e_x2533_ -1
     x896 c_u_x2611_ -1
     x896 c_u_x3662_ 1
     x896 c_u_x3679_ 1
     x896 c_u_x3685_ 1
     x896 c_u_x3686_ 1
     x896 c_u_x3689_ 1
     x896 c_u_x3690_ 1
     x896 c_u_x3694_ 1
     x896 c_u_x3695_ 1
     x896 c_u_x3696_ 1
     x896 c_u_x3699_ 1
     x896 c_u_x3700_ 1
     x896 c_u_x3701_ 1
     x896 c_u_x3702_ 1
     x896 c_u_x3703_ 1
     x896 c_u_x3704_ 1
     x896 c_u_x3705_ 1
     x896 c_u_x3706_ 1
     x897 c_e_x2533_ -1
     x897 c_u_x2612_ -1
     x897 c_u_x3663_ 1
     x897 c_u_x3686_ 1
     x897 c_u_x3690_ 1
     x897 c_u_x3695_ 1
     x897 c_u_x3696_ 1
     x897 c_u_x3700_ 1
     x897 c_u_x3701_ 1
     x897 c_u_x3702_ 1
     x897 c_u_x3703_ 1
     x897 c_u_x3704_ 1
     x897 c_u_x3705_ 1
     x897 c_u_x3706_ 1
     x898 c_e_x2533_ -1
     x898 c_u_x2613_ -1
     x898 c_u_x2770_ -1
     x898 c_u_x3664_ 1
     x898 c_u_x3696_ 1
     x898 c_u_x3697_ 1
     x898 c_u_x3701_ 1
     x898 c_u_x3702_ 1
     x898 c_u_x3703_ 1
     x898 c_u_x3704_ 1
     x898 c_u_x3705_ 1
     x898 c_u_x3706_ 1
     x899 c_e_x2533_ -1
     x899 c_u_x2614_ -1
     x899 c_u_x3691_ 1
     x899 c_u_x3697_ 1
     x899 c_u_x3698_ 1
     x899 c_u_x3702_ 1
     x899 c_u_x3703_ 1
     x899 c_u_x3704_ 1
     x899 c_u_x3705_ 1
     x899 c_u_x3706_ 1
     x900 c_e_x2533_ -1
     x900 c_u_x2615_ -1
     x900 c_u_x3665_ 1
     x900 c_u_x3683_ 1
     x900 c_u_x3687_ 1
     x900 c_u_x3691_ 1
     x900 c_u_x3692_ 1
     x900 c_u_x3697_ 1
     x900 c_u_x3698_ 1
     x900 c_u_x3699_ 1
     x900 c_u_x3703_ 1
     x900 c_u_x3704_ 1
     x900 c_u_x3705_ 1
     x900 c_u_x3706_ 1
     x901 c_e_x2533_ -1
     x901 c_u_x2616_ -1
     x901 c_u_x3666_ 1
     x901 c_u_x3683_ 1
     x901 c_u_x3684_ 1
     x901 c_u_x3687_ 1
     x901 c_u_x3688_ 1
     x901 c_u_x3691_ 1
     x901 c_u_x3692_ 1
     x901 c_u_x3693_ 1
     x901 c_u_x3697_ 1
     x901 c_u_x3698_ 1
     x901 c_u_x3699_ 1
     x901 c_u_x3700_ 1
     x901 c_u_x3703_ 1
     x901 c_u_x3704_ 1
     x901 c_u_x3705_ 1
     x901 c_u_x3706_ 1
     x902 c_e_x2533_ -1
     x902 c_u_x2634_ -1
     x902 c_u_x3667_ 1
     x902 c_u_x3680_ 1
     x902 c_u_x3684_ 1
     x902 c_u_x3685_ 1
     x902 c_u_x3686_ 1
     x902 c_u_x3689_ 1
     x902 c_u_x3690_ 1
     x902 c_u_x3694_ 1
     x902 c_u_x3695_ 1
     x902 c_u_x3696_ 1
     x902 c_u_x3700_ 1
     x902 c_u_x3701_ 1
     x902 c_u_x3702_ 1
     x902 c_u_x3704_ 1
     x902 c_u_x3705_ 1
     x902 c_u_x3706_ 1
     x903 c_e_x2533_ -1
     x903 c_u_x2635_ -1
     x903 c_u_x3668_ 1
     x903 c_u_x3685_ 1
     x903 c_u_x3686_ 1
     x903 c_u_x3690_ 1
     x903 c_u_x3695_ 1
     x903 c_u_x3696_ 1
     x903 c_u_x3701_ 1
     x903 c_u_x3702_ 1
     x903 c_u_x3705_ 1
     x903 c_u_x3706_ 1
     x904 c_e_x2533_ -1
     x904 c_u_x2636_ -1
     x904 c_u_x2770_ -1
     x904 c_u_x3669_ 1
     x904 c_u_x3686_ 1
     x904 c_u_x3696_ 1
     x904 c_u_x3702_ 1
     x904 c_u_x3706_ 1
     x905 c_e_x2533_ -1
     x905 c_u_x2637_ -1
     x905 c_u_x3670_ 1
     x905 c_u_x3683_ 1
     x905 c_u_x3691_ 1
     x905 c_u_x3697_ 1
     x905 c_u_x3703_ 1
     x906 c_e_x2533_ -1
     x906 c_u_x2638_ -1
     x906 c_u_x2761_ -1
     x906 c_u_x3671_ 1
     x906 c_u_x3683_ 1
     x906 c_u_x3684_ 1
     x906 c_u_x3687_ 1
     x906 c_u_x3691_ 1
     x906 c_u_x3692_ 1
     x906 c_u_x3697_ 1
     x906 c_u_x3698_ 1
     x906 c_u_x3703_ 1
     x906 c_u_x3704_ 1
     x907 c_e_x2533_ -1
     x907 c_u_x2639_ -1
     x907 c_u_x2761_ -1
     x907 c_u_x3672_ 1
     x907 c_u_x3683_ 1
     x907 c_u_x3684_ 1
     x907 c_u_x3685_ 1
     x907 c_u_x3687_ 1
     x907 c_u_x3688_ 1
     x907 c_u_x3691_ 1
     x907 c_u_x3692_ 1
     x907 c_u_x3693_ 1
     x907 c_u_x3697_ 1
     x907 c_u_x3698_ 1
     x907 c_u_x3699_ 1
     x907 c_u_x3703_ 1
     x907 c_u_x3704_ 1
     x907 c_u_x3705_ 1
     x908 c_e_x2533_ -1
     x908 c_u_x2651_ -1
     x908 c_u_x3673_ 1
     x908 c_u_x3681_ 1
     x908 c_u_x3683_ 1
     x908 c_u_x3684_ 1
     x908 c_u_x3685_ 1
     x908 c_u_x3686_ 1
     x908 c_u_x3689_ 1
     x908 c_u_x3690_ 1
     x908 c_u_x3695_ 1
     x908 c_u_x3696_ 1
     x908 c_u_x3701_ 1
     x908 c_u_x3702_ 1
     x908 c_u_x3706_ 1
     x909 c_e_x2533_ -1
     x909 c_u_x2652_ -1
     x909 c_u_x3674_ 1
     x909 c_u_x3683_ 1
     x909 c_u_x3684_ 1
     x909 c_u_x3685_ 1
     x909 c_u_x3686_ 1
     x909 c_u_x3690_ 1
     x909 c_u_x3696_ 1
     x909 c_u_x3702_ 1
     x910 c_e_x2533_ -1
     x910 c_u_x2653_ -1
     x910 c_u_x3675_ 1
     x910 c_u_x3683_ 1
     x910 c_u_x3684_ 1
     x910 c_u_x3685_ 1
     x910 c_u_x3686_ 1
     x910 c_u_x3687_ 1
     x910 c_u_x3691_ 1
     x910 c_u_x3697_ 1
     x911 c_e_x2533_ -1
     x911 c_u_x2654_ -1
     x911 c_u_x3676_ 1
     x911 c_u_x3683_ 1
     x911 c_u_x3684_ 1
     x911 c_u_x3685_ 1
     x911 c_u_x3686_ 1
     x911 c_u_x3687_ 1
     x911 c_u_x3688_ 1
     x911 c_u_x3691_ 1
     x911 c_u_x3692_ 1
     x911 c_u_x3697_ 1
     x911 c_u_x3698_ 1
     x911 c_u_x3703_ 1
     x912 c_e_x2533_ -1
     x912 c_u_x2664_ -1
     x912 c_u_x3677_ 1
     x912 c_u_x3682_ 1
     x912 c_u_x3683_ 1
     x912 c_u_x3684_ 1
     x912 c_u_x3685_ 1
     x912 c_u_x3686_ 1
     x912 c_u_x3687_ 1
     x912 c_u_x3688_ 1
     x912 c_u_x3689_ 1
     x912 c_u_x3690_ 1
     x912 c_u_x3691_ 1
     x912 c_u_x3695_ 1
     x912 c_u_x3696_ 1
     x912 c_u_x3702_ 1
     x913 c_e_x2533_ -1
     x913 c_u_x2666_ -1
     x913 c_u_x3678_ 1
     x913 c_u_x3683_ 1
     x913 c_u_x3684_ 1
     x913 c_u_x3685_ 1
     x913 c_u_x3686_ 1
     x913 c_u_x3687_ 1
     x913 c_u_x3688_ 1
     x913 c_u_x3689_ 1
     x913 c_u_x3690_ 1
     x913 c_u_x3691_ 1
     x913 c_u_x3692_ 1
     x913 c_u_x3696_ 1
     x913 c_u_x3697_ 1
     x914 c_e_x2535_ -1
     x914 c_u_x2591_ -1
     x914 c_u_x3683_ 1
     x914 c_u_x3712_ 1
     x914 c_u_x3716_ 1
     x914 c_u_x3717_ 1
     x914 c_u_x3718_ 1
     x914 c_u_x3719_ 1
     x914 c_u_x3720_ 1
     x914 c_u_x3721_ 1
     x914 c_u_x3722_ 1
     x914 c_u_x3723_ 1
     x914 c_u_x3724_ 1
     x914 c_u_x3725_ 1
     x914 c_u_x3726_ 1
     x914 c_u_x3727_ 1
     x914 c_u_x3728_ 1
     x914 c_u_x3729_ 1
     x914 c_u_x3730_ 1
     x914 c_u_x3758_ 1
     x914 c_u_x3760_ 1
     x914 c_u_x3761_ 1
     x914 c_u_x3762_ 1
     x915 c_e_x2535_ -1
     x915 c_u_x2592_ -1
     x915 c_u_x3684_ 1
     x915 c_u_x3713_ 1
     x915 c_u_x3717_ 1
     x915 c_u_x3718_ 1
     x915 c_u_x3719_ 1
     x915 c_u_x3720_ 1
     x915 c_u_x3721_ 1
     x915 c_u_x3722_ 1
     x915 c_u_x3723_ 1
     x915 c_u_x3724_ 1
     x915 c_u_x3725_ 1
     x915 c_u_x3726_ 1
     x915 c_u_x3727_ 1
     x915 c_u_x3728_ 1
     x915 c_u_x3729_ 1
     x915 c_u_x3730_ 1
     x915 c_u_x3761_ 1
     x915 c_u_x3762_ 1
     x916 c_e_x2535_ -1
     x916 c_u_x2593_ -1
     x916 c_u_x3685_ 1
     x916 c_u_x3713_ 1
     x916 c_u_x3714_ 1
     x916 c_u_x3718_ 1
     x916 c_u_x3719_ 1
     x916 c_u_x3720_ 1
     x916 c_u_x3721_ 1
     x916 c_u_x3722_ 1
     x916 c_u_x3723_ 1
     x916 c_u_x3724_ 1
     x916 c_u_x3725_ 1
     x916 c_u_x3726_ 1
     x916 c_u_x3727_ 1
     x916 c_u_x3728_ 1
     x916 c_u_x3729_ 1
     x916 c_u_x3730_ 1
     x916 c_u_x3761_ 1
     x916 c_u_x3762_ 1
     x917 c_e_x2535_ -1
     x917 c_u_x2594_ -1
     x917 c_u_x3686_ 1
     x917 c_u_x3709_ 1
     x917 c_u_x3713_ 1
     x917 c_u_x3714_ 1
     x917 c_u_x3715_ 1
     x917 c_u_x3719_ 1
     x917 c_u_x3720_ 1
     x917 c_u_x3721_ 1
     x917 c_u_x3722_ 1
     x917 c_u_x3723_ 1
     x917 c_u_x3724_ 1
     x917 c_u_x3725_ 1
     x917 c_u_x3726_ 1
     x917 c_u_x3727_ 1
     x917 c_u_x3728_ 1
     x917 c_u_x3729_ 1
     x917 c_u_x3730_ 1
     x917 c_u_x3757_ 1
     x917 c_u_x3759_ 1
     x917 c_u_x3761_ 1
     x917 c_u_x3762_ 1
     x918 c_e_x2535_ -1
     x918 c_u_x2612_ -1
     x918 c_u_x3687_ 1
     x918 c_u_x3712_ 1
     x918 c_u_x3717_ 1
     x918 c_u_x3718_ 1
     x918 c_u_x3722_ 1
     x918 c_u_x3723_ 1
     x918 c_u_x3724_ 1
     x918 c_u_x3725_ 1
     x918 c_u_x3726_ 1
     x918 c_u_x3727_ 1
     x918 c_u_x3728_ 1
     x918 c_u_x3729_ 1
     x918 c_u_x3730_ 1
     x919 c_e_x2535_ -1
     x919 c_u_x2613_ -1
     x919 c_u_x2770_ -1
     x919 c_u_x3688_ 1
     x919 c_u_x3718_ 1
     x919 c_u_x3719_ 1
     x919 c_u_x3723_ 1
     x919 c_u_x3724_ 1
     x919 c_u_x3725_ 1
     x919 c_u_x3726_ 1
     x919 c_u_x3727_ 1
     x919 c_u_x3728_ 1
     x919 c_u_x3729_ 1
     x919 c_u_x3730_ 1
     x920 c_e_x2535_ -1
     x920 c_u_x2614_ -1
     x920 c_u_x3689_ 1
     x920 c_u_x3713_ 1
     x920 c_u_x3719_ 1
     x920 c_u_x3720_ 1
     x920 c_u_x3724_ 1
     x920 c_u_x3725_ 1
     x920 c_u_x3726_ 1
     x920 c_u_x3727_ 1
     x920 c_u_x3728_ 1
     x920 c_u_x3729_ 1
     x920 c_u_x3730_ 1
     x921 c_e_x2535_ -1
     x921 c_u_x2615_ -1
     x921 c_u_x3690_ 1
     x921 c_u_x3709_ 1
     x921 c_u_x3713_ 1
     x921 c_u_x3714_ 1
     x921 c_u_x3719_ 1
     x921 c_u_x3720_ 1
     x921 c_u_x3721_ 1
     x921 c_u_x3725_ 1
     x921 c_u_x3726_ 1
     x921 c_u_x3727_ 1
     x921 c_u_x3728_ 1
     x921 c_u_x3729_ 1
     x921 c_u_x3730_ 1
     x922 c_e_x2535_ -1
     x922 c_u_x2634_ -1
     x922 c_u_x3691_ 1
     x922 c_u_x3711_ 1
     x922 c_u_x3712_ 1
     x922 c_u_x3716_ 1
     x922 c_u_x3717_ 1
     x922 c_u_x3718_ 1
     x922 c_u_x3722_ 1
     x922 c_u_x3723_ 1
     x922 c_u_x3724_ 1
     x922 c_u_x3726_ 1
     x922 c_u_x3727_ 1
     x922 c_u_x3728_ 1
     x922 c_u_x3729_ 1
     x922 c_u_x3730_ 1
     x923 c_e_x2535_ -1
     x923 c_u_x2635_ -1
     x923 c_u_x3692_ 1
     x923 c_u_x3712_ 1
     x923 c_u_x3717_ 1
     x923 c_u_x3718_ 1
     x923 c_u_x3723_ 1
     x923 c_u_x3724_ 1
     x923 c_u_x3727_ 1
     x923 c_u_x3728_ 1
     x923 c_u_x3729_ 1
     x923 c_u_x3730_ 1
     x924 c_e_x2535_ -1
     x924 c_u_x2636_ -1
     x924 c_u_x2770_ -1
     x924 c_u_x3693_ 1
     x924 c_u_x3718_ 1
     x924 c_u_x3724_ 1
     x924 c_u_x3728_ 1
     x924 c_u_x3729_ 1
     x924 c_u_x3730_ 1
     x925 c_e_x2535_ -1
     x925 c_u_x2637_ -1
     x925 c_u_x3694_ 1
     x925 c_u_x3713_ 1
     x925 c_u_x3719_ 1
     x925 c_u_x3725_ 1
     x925 c_u_x3729_ 1
     x925 c_u_x3730_ 1
     x926 c_e_x2535_ -1
     x926 c_u_x2638_ -1
     x926 c_u_x2761_ -1
     x926 c_u_x3695_ 1
     x926 c_u_x3709_ 1
     x926 c_u_x3713_ 1
     x926 c_u_x3714_ 1
     x926 c_u_x3719_ 1
     x926 c_u_x3720_ 1
     x926 c_u_x3725_ 1
     x926 c_u_x3726_ 1
     x926 c_u_x3729_ 1
     x926 c_u_x3730_ 1
     x927 c_e_x2535_ -1
     x927 c_u_x2639_ -1
     x927 c_u_x2761_ -1
     x927 c_u_x3696_ 1
     x927 c_u_x3709_ 1
     x927 c_u_x3710_ 1
     x927 c_u_x3713_ 1
     x927 c_u_x3714_ 1
     x927 c_u_x3715_ 1
     x927 c_u_x3719_ 1
     x927 c_u_x3720_ 1
     x927 c_u_x3721_ 1
     x927 c_u_x3725_ 1
     x927 c_u_x3726_ 1
     x927 c_u_x3727_ 1
     x927 c_u_x3729_ 1
     x927 c_u_x3730_ 1
     x928 c_e_x2535_ -1
     x928 c_u_x2650_ -1
     x928 c_u_x3697_ 1
     x928 c_u_x3707_ 1
     x928 c_u_x3710_ 1
     x928 c_u_x3711_ 1
     x928 c_u_x3712_ 1
     x928 c_u_x3716_ 1
     x928 c_u_x3717_ 1
     x928 c_u_x3718_ 1
     x928 c_u_x3722_ 1
     x928 c_u_x3723_ 1
     x928 c_u_x3724_ 1
     x928 c_u_x3727_ 1
     x928 c_u_x3728_ 1
     x928 c_u_x3729_ 1
     x928 c_u_x3730_ 1
     x929 c_e_x2535_ -1
     x929 c_u_x2651_ -1
     x929 c_u_x3698_ 1
     x929 c_u_x3711_ 1
     x929 c_u_x3712_ 1
     x929 c_u_x3717_ 1
     x929 c_u_x3718_ 1
     x929 c_u_x3723_ 1
     x929 c_u_x3724_ 1
     x929 c_u_x3728_ 1
     x929 c_u_x3730_ 1
     x930 c_e_x2535_ -1
     x930 c_u_x2652_ -1
     x930 c_u_x3699_ 1
     x930 c_u_x3712_ 1
     x930 c_u_x3718_ 1
     x930 c_u_x3724_ 1
     x931 c_e_x2535_ -1
     x931 c_u_x2653_ -1
     x931 c_u_x3700_ 1
     x931 c_u_x3709_ 1
     x931 c_u_x3713_ 1
     x931 c_u_x3719_ 1
     x932 c_e_x2535_ -1
     x932 c_u_x2654_ -1
     x932 c_u_x3701_ 1
     x932 c_u_x3709_ 1
     x932 c_u_x3710_ 1
     x932 c_u_x3713_ 1
     x932 c_u_x3714_ 1
     x932 c_u_x3719_ 1
     x932 c_u_x3720_ 1
     x932 c_u_x3725_ 1
     x932 c_u_x3729_ 1
     x933 c_e_x2535_ -1
     x933 c_u_x2656_ -1
     x933 c_u_x3702_ 1
     x933 c_u_x3709_ 1
     x933 c_u_x3710_ 1
     x933 c_u_x3711_ 1
     x933 c_u_x3713_ 1
     x933 c_u_x3714_ 1
     x933 c_u_x3715_ 1
     x933 c_u_x3719_ 1
     x933 c_u_x3720_ 1
     x933 c_u_x3721_ 1
     x933 c_u_x3725_ 1
     x933 c_u_x3726_ 1
     x933 c_u_x3729_ 1
     x933 c_u_x3730_ 1
     x934 c_e_x2535_ -1
     x934 c_u_x2662_ -1
     x934 c_u_x3703_ 1
     x934 c_u_x3708_ 1
     x934 c_u_x3709_ 1
     x934 c_u_x3710_ 1
     x934 c_u_x3711_ 1
     x934 c_u_x3712_ 1
     x934 c_u_x3716_ 1
     x934 c_u_x3717_ 1
     x934 c_u_x3718_ 1
     x934 c_u_x3723_ 1
     x934 c_u_x3724_ 1
     x934 c_u_x3728_ 1
     x935 c_e_x2535_ -1
     x935 c_u_x2664_ -1
     x935 c_u_x3704_ 1
     x935 c_u_x3709_ 1
     x935 c_u_x3710_ 1
     x935 c_u_x3711_ 1
     x935 c_u_x3712_ 1
     x935 c_u_x3713_ 1
     x935 c_u_x3717_ 1
     x935 c_u_x3718_ 1
     x935 c_u_x3724_ 1
     x936 c_e_x2535_ -1
     x936 c_u_x2666_ -1
     x936 c_u_x3705_ 1
     x936 c_u_x3709_ 1
     x936 c_u_x3710_ 1
     x936 c_u_x3711_ 1
     x936 c_u_x3712_ 1
     x936 c_u_x3713_ 1
     x936 c_u_x3714_ 1
     x936 c_u_x3718_ 1
     x936 c_u_x3719_ 1
     x937 c_e_x2535_ -1
     x937 c_u_x2668_ -1
     x937 c_u_x3706_ 1
     x937 c_u_x3709_ 1
     x937 c_u_x3710_ 1
     x937 c_u_x3711_ 1
     x937 c_u_x3712_ 1
     x937 c_u_x3713_ 1
     x937 c_u_x3714_ 1
     x937 c_u_x3715_ 1
     x937 c_u_x3719_ 1
     x937 c_u_x3720_ 1
     x937 c_u_x3725_ 1
     x938 c_e_x2537_ -1
     x938 c_u_x2612_ -1
     x938 c_u_x3709_ 1
     x938 c_u_x3738_ 1
     x938 c_u_x3742_ 1
     x938 c_u_x3743_ 1
     x938 c_u_x3744_ 1
     x938 c_u_x3745_ 1
     x938 c_u_x3746_ 1
     x938 c_u_x3747_ 1
     x938 c_u_x3748_ 1
     x938 c_u_x3749_ 1
     x938 c_u_x3750_ 1
     x938 c_u_x3751_ 1
     x938 c_u_x3752_ 1
     x938 c_u_x3753_ 1
     x938 c_u_x3754_ 1
     x938 c_u_x3755_ 1
     x938 c_u_x3756_ 1
     x938 c_u_x3788_ 1
     x938 c_u_x3790_ 1
     x939 c_e_x2537_ -1
     x939 c_u_x2613_ -1
     x939 c_u_x2770_ -1
     x939 c_u_x3710_ 1
     x939 c_u_x3739_ 1
     x939 c_u_x3743_ 1
     x939 c_u_x3744_ 1
     x939 c_u_x3745_ 1
     x939 c_u_x3746_ 1
     x939 c_u_x3747_ 1
     x939 c_u_x3748_ 1
     x939 c_u_x3749_ 1
     x939 c_u_x3750_ 1
     x939 c_u_x3751_ 1
     x939 c_u_x3752_ 1
     x939 c_u_x3753_ 1
     x939 c_u_x3754_ 1
     x939 c_u_x3755_ 1
     x939 c_u_x3756_ 1
     x940 c_e_x2537_ -1
     x940 c_u_x2614_ -1
     x940 c_u_x3711_ 1
     x940 c_u_x3739_ 1
     x940 c_u_x3740_ 1
     x940 c_u_x3744_ 1
     x940 c_u_x3745_ 1
     x940 c_u_x3746_ 1
     x940 c_u_x3747_ 1
     x940 c_u_x3748_ 1
     x940 c_u_x3749_ 1
     x940 c_u_x3750_ 1
     x940 c_u_x3751_ 1
     x940 c_u_x3752_ 1
     x940 c_u_x3753_ 1
     x940 c_u_x3754_ 1
     x940 c_u_x3755_ 1
     x940 c_u_x3756_ 1
     x941 c_e_x2537_ -1
     x941 c_u_x2615_ -1
     x941 c_u_x3712_ 1
     x941 c_u_x3735_ 1
     x941 c_u_x3739_ 1
     x941 c_u_x3740_ 1
     x941 c_u_x3741_ 1
     x941 c_u_x3745_ 1
     x941 c_u_x3746_ 1
     x941 c_u_x3747_ 1
     x941 c_u_x3748_ 1
     x941 c_u_x3749_ 1
     x941 c_u_x3750_ 1
     x941 c_u_x3751_ 1
     x941 c_u_x3752_ 1
     x941 c_u_x3753_ 1
     x941 c_u_x3754_ 1
     x941 c_u_x3755_ 1
     x941 c_u_x3756_ 1
     x941 c_u_x3787_ 1
     x941 c_u_x3789_ 1
     x942 c_e_x2537_ -1
     x942 c_u_x2634_ -1
     x942 c_u_x3713_ 1
     x942 c_u_x3734_ 1
     x942 c_u_x3737_ 1
     x942 c_u_x3738_ 1
     x942 c_u_x3742_ 1
     x942 c_u_x3743_ 1
     x942 c_u_x3744_ 1
     x942 c_u_x3747_ 1
     x942 c_u_x3748_ 1
     x942 c_u_x3749_ 1
     x942 c_u_x3750_ 1
     x942 c_u_x3751_ 1
     x942 c_u_x3752_ 1
     x942 c_u_x3753_ 1
     x942 c_u_x3754_ 1
     x942 c_u_x3755_ 1
     x942 c_u_x3756_ 1
     x942 c_u_x3788_ 1
     x942 c_u_x3790_ 1
     x943 c_e_x2537_ -1
     x943 c_u_x2635_ -1
     x943 c_u_x3714_ 1
     x943 c_u_x3738_ 1
     x943 c_u_x3743_ 1
     x943 c_u_x3744_ 1
     x943 c_u_x3748_ 1
     x943 c_u_x3749_ 1
     x943 c_u_x3750_ 1
     x943 c_u_x3751_ 1
     x943 c_u_x3752_ 1
     x943 c_u_x3753_ 1
     x943 c_u_x3754_ 1
     x943 c_u_x3755_ 1
     x943 c_u_x3756_ 1
     x944 c_e_x2537_ -1
     x944 c_u_x2636_ -1
     x944 c_u_x2770_ -1
     x944 c_u_x3715_ 1
     x944 c_u_x3744_ 1
     x944 c_u_x3745_ 1
     x944 c_u_x3749_ 1
     x944 c_u_x3750_ 1
     x944 c_u_x3751_ 1
     x944 c_u_x3752_ 1
     x944 c_u_x3753_ 1
     x944 c_u_x3754_ 1
     x944 c_u_x3755_ 1
     x944 c_u_x3756_ 1
     x945 c_e_x2537_ -1
     x945 c_u_x2637_ -1
     x945 c_u_x3716_ 1
     x945 c_u_x3739_ 1
     x945 c_u_x3745_ 1
     x945 c_u_x3746_ 1
     x945 c_u_x3750_ 1
     x945 c_u_x3751_ 1
     x945 c_u_x3752_ 1
     x945 c_u_x3753_ 1
     x945 c_u_x3754_ 1
     x945 c_u_x3755_ 1
     x945 c_u_x3756_ 1
     x946 c_e_x2537_ -1
     x946 c_u_x2638_ -1
     x946 c_u_x2761_ -1
     x946 c_u_x3717_ 1
     x946 c_u_x3735_ 1
     x946 c_u_x3739_ 1
     x946 c_u_x3740_ 1
     x946 c_u_x3745_ 1
     x946 c_u_x3746_ 1
     x946 c_u_x3747_ 1
     x946 c_u_x3751_ 1
     x946 c_u_x3752_ 1
     x946 c_u_x3753_ 1
     x946 c_u_x3754_ 1
     x946 c_u_x3755_ 1
     x946 c_u_x3756_ 1
     x947 c_e_x2537_ -1
     x947 c_u_x2639_ -1
     x947 c_u_x2761_ -1
     x947 c_u_x3718_ 1
     x947 c_u_x3733_ 1
     x947 c_u_x3735_ 1
     x947 c_u_x3736_ 1
     x947 c_u_x3739_ 1
     x947 c_u_x3740_ 1
     x947 c_u_x3741_ 1
     x947 c_u_x3745_ 1
     x947 c_u_x3746_ 1
     x947 c_u_x3747_ 1
     x947 c_u_x3748_ 1
     x947 c_u_x3751_ 1
     x947 c_u_x3752_ 1
     x947 c_u_x3753_ 1
     x947 c_u_x3754_ 1
     x947 c_u_x3755_ 1
     x947 c_u_x3756_ 1
     x947 c_u_x3787_ 1
     x947 c_u_x3789_ 1
     x948 c_e_x2537_ -1
     x948 c_u_x2650_ -1
     x948 c_u_x3719_ 1
     x948 c_u_x3733_ 1
     x948 c_u_x3734_ 1
     x948 c_u_x3737_ 1
     x948 c_u_x3738_ 1
     x948 c_u_x3742_ 1
     x948 c_u_x3743_ 1
     x948 c_u_x3744_ 1
     x948 c_u_x3748_ 1
     x948 c_u_x3749_ 1
     x948 c_u_x3750_ 1
     x948 c_u_x3752_ 1
     x948 c_u_x3753_ 1
     x948 c_u_x3754_ 1
     x948 c_u_x3755_ 1
     x948 c_u_x3756_ 1
     x949 c_e_x2537_ -1
     x949 c_u_x2651_ -1
     x949 c_u_x3720_ 1
     x949 c_u_x3734_ 1
     x949 c_u_x3738_ 1
     x949 c_u_x3743_ 1
     x949 c_u_x3744_ 1
     x949 c_u_x3749_ 1
     x949 c_u_x3750_ 1
     x949 c_u_x3753_ 1
     x949 c_u_x3754_ 1
     x949 c_u_x3755_ 1
     x949 c_u_x3756_ 1
     x950 c_e_x2537_ -1
     x950 c_u_x2652_ -1
     x950 c_u_x3721_ 1
     x950 c_u_x3744_ 1
     x950 c_u_x3750_ 1
     x950 c_u_x3754_ 1
     x950 c_u_x3755_ 1
     x950 c_u_x3756_ 1
     x951 c_e_x2537_ -1
     x951 c_u_x2653_ -1
     x951 c_u_x3722_ 1
     x951 c_u_x3739_ 1
     x951 c_u_x3745_ 1
     x951 c_u_x3751_ 1
     x951 c_u_x3755_ 1
     x951 c_u_x3756_ 1
     x952 c_e_x2537_ -1
     x952 c_u_x2654_ -1
     x952 c_u_x3723_ 1
     x952 c_u_x3733_ 1
     x952 c_u_x3735_ 1
     x952 c_u_x3739_ 1
     x952 c_u_x3740_ 1
     x952 c_u_x3745_ 1
     x952 c_u_x3746_ 1
     x952 c_u_x3751_ 1
     x952 c_u_x3752_ 1
     x952 c_u_x3755_ 1
     x952 c_u_x3756_ 1
     x953 c_e_x2537_ -1
     x953 c_u_x2656_ -1
     x953 c_u_x3724_ 1
     x953 c_u_x3733_ 1
     x953 c_u_x3734_ 1
     x953 c_u_x3735_ 1
     x953 c_u_x3736_ 1
     x953 c_u_x3739_ 1
     x953 c_u_x3740_ 1
     x953 c_u_x3741_ 1
     x953 c_u_x3745_ 1
     x953 c_u_x3746_ 1
     x953 c_u_x3747_ 1
     x953 c_u_x3751_ 1
     x953 c_u_x3752_ 1
     x953 c_u_x3753_ 1
     x953 c_u_x3755_ 1
     x953 c_u_x3756_ 1
     x954 c_e_x2537_ -1
     x954 c_u_x2662_ -1
     x954 c_u_x3725_ 1
     x954 c_u_x3733_ 1
     x954 c_u_x3734_ 1
     x954 c_u_x3737_ 1
     x954 c_u_x3738_ 1
     x954 c_u_x3743_ 1
     x954 c_u_x3744_ 1
     x954 c_u_x3749_ 1
     x954 c_u_x3750_ 1
     x954 c_u_x3754_ 1
     x954 c_u_x3756_ 1
     x955 c_e_x2537_ -1
     x955 c_u_x2664_ -1
     x955 c_u_x3726_ 1
     x955 c_u_x3733_ 1
     x955 c_u_x3734_ 1
     x955 c_u_x3738_ 1
     x955 c_u_x3744_ 1
     x955 c_u_x3750_ 1
     x956 c_e_x2537_ -1
     x956 c_u_x2666_ -1
     x956 c_u_x3727_ 1
     x956 c_u_x3733_ 1
     x956 c_u_x3734_ 1
     x956 c_u_x3735_ 1
     x956 c_u_x3739_ 1
     x956 c_u_x3745_ 1
     x957 c_e_x2537_ -1
     x957 c_u_x2668_ -1
     x957 c_u_x3728_ 1
     x957 c_u_x3733_ 1
     x957 c_u_x3734_ 1
     x957 c_u_x3735_ 1
     x957 c_u_x3736_ 1
     x957 c_u_x3739_ 1
     x957 c_u_x3740_ 1
     x957 c_u_x3745_ 1
     x957 c_u_x3746_ 1
     x957 c_u_x3751_ 1
     x957 c_u_x3755_ 1
     x958 c_e_x2537_ -1
     x958 c_u_x2682_ -1
     x958 c_u_x2774_ -1
     x958 c_u_x3729_ 1
     x958 c_u_x3731_ 1
     x958 c_u_x3733_ 1
     x958 c_u_x3734_ 1
     x958 c_u_x3735_ 1
     x958 c_u_x3736_ 1
     x958 c_u_x3737_ 1
     x958 c_u_x3738_ 1
     x958 c_u_x3739_ 1
     x958 c_u_x3743_ 1
     x958 c_u_x3744_ 1
     x958 c_u_x3750_ 1
     x959 c_e_x2537_ -1
     x959 c_u_x2684_ -1
     x959 c_u_x3730_ 1
     x959 c_u_x3732_ 1
     x959 c_u_x3733_ 1
     x959 c_u_x3734_ 1
     x959 c_u_x3735_ 1
     x959 c_u_x3736_ 1
     x959 c_u_x3737_ 1
     x959 c_u_x3738_ 1
     x959 c_u_x3739_ 1
     x959 c_u_x3740_ 1
     x959 c_u_x3744_ 1
     x959 c_u_x3745_ 1
     x960 c_e_x2539_ -1
     x960 c_u_x2613_ -1
     x960 c_u_x2770_ -1
     x960 c_u_x3733_ 1
     x960 c_u_x3770_ 1
     x960 c_u_x3771_ 1
     x960 c_u_x3772_ 1
     x960 c_u_x3773_ 1
     x960 c_u_x3774_ 1
     x960 c_u_x3775_ 1
     x960 c_u_x3776_ 1
     x960 c_u_x3777_ 1
     x960 c_u_x3778_ 1
     x960 c_u_x3779_ 1
     x960 c_u_x3780_ 1
     x960 c_u_x3781_ 1
     x960 c_u_x3782_ 1
     x960 c_u_x3783_ 1
     x960 c_u_x3784_ 1
     x960 c_u_x3785_ 1
     x960 c_u_x3786_ 1
     x960 c_u_x3816_ 1
     x960 c_u_x3817_ 1
     x960 c_u_x3949_ 1
     x960 c_u_x3950_ 1
     x960 c_u_x3951_ 1
     x961 c_e_x2539_ -1
     x961 c_u_x2614_ -1
     x961 c_u_x3734_ 1
     x961 c_u_x3767_ 1
     x961 c_u_x3771_ 1
     x961 c_u_x3772_ 1
     x961 c_u_x3773_ 1
     x961 c_u_x3774_ 1
     x961 c_u_x3775_ 1
     x961 c_u_x3776_ 1
     x961 c_u_x3777_ 1
     x961 c_u_x3778_ 1
     x961 c_u_x3779_ 1
     x961 c_u_x3780_ 1
     x961 c_u_x3781_ 1
     x961 c_u_x3782_ 1
     x961 c_u_x3783_ 1
     x961 c_u_x3784_ 1
     x961 c_u_x3785_ 1
     x961 c_u_x3786_ 1
     x961 c_u_x3815_ 1
     x961 c_u_x3816_ 1
     x961 c_u_x3817_ 1
     x961 c_u_x3950_ 1
     x961 c_u_x3951_ 1
     x962 c_e_x2539_ -1
     x962 c_u_x2635_ -1
     x962 c_u_x3735_ 1
     x962 c_u_x3766_ 1
     x962 c_u_x3770_ 1
     x962 c_u_x3774_ 1
     x962 c_u_x3775_ 1
     x962 c_u_x3776_ 1
     x962 c_u_x3777_ 1
     x962 c_u_x3778_ 1
     x962 c_u_x3779_ 1
     x962 c_u_x3780_ 1
     x962 c_u_x3781_ 1
     x962 c_u_x3782_ 1
     x962 c_u_x3783_ 1
     x962 c_u_x3784_ 1
     x962 c_u_x3785_ 1
     x962 c_u_x3786_ 1
     x962 c_u_x3949_ 1
     x963 c_e_x2539_ -1
     x963 c_u_x2636_ -1
     x963 c_u_x2770_ -1
     x963 c_u_x3736_ 1
     x963 c_u_x3771_ 1
     x963 c_u_x3775_ 1
     x963 c_u_x3776_ 1
     x963 c_u_x3777_ 1
     x963 c_u_x3778_ 1
     x963 c_u_x3779_ 1
     x963 c_u_x3780_ 1
     x963 c_u_x3781_ 1
     x963 c_u_x3782_ 1
     x963 c_u_x3783_ 1
     x963 c_u_x3784_ 1
     x963 c_u_x3785_ 1
     x963 c_u_x3786_ 1
     x964 c_e_x2539_ -1
     x964 c_u_x2637_ -1
     x964 c_u_x3737_ 1
     x964 c_u_x3771_ 1
     x964 c_u_x3772_ 1
     x964 c_u_x3776_ 1
     x964 c_u_x3777_ 1
     x964 c_u_x3778_ 1
     x964 c_u_x3779_ 1
     x964 c_u_x3780_ 1
     x964 c_u_x3781_ 1
     x964 c_u_x3782_ 1
     x964 c_u_x3783_ 1
     x964 c_u_x3784_ 1
     x964 c_u_x3785_ 1
     x964 c_u_x3786_ 1
     x965 c_e_x2539_ -1
     x965 c_u_x2638_ -1
     x965 c_u_x2761_ -1
     x965 c_u_x3738_ 1
     x965 c_u_x3763_ 1
     x965 c_u_x3767_ 1
     x965 c_u_x3771_ 1
     x965 c_u_x3772_ 1
     x965 c_u_x3773_ 1
     x965 c_u_x3777_ 1
     x965 c_u_x3778_ 1
     x965 c_u_x3779_ 1
     x965 c_u_x3780_ 1
     x965 c_u_x3781_ 1
     x965 c_u_x3782_ 1
     x965 c_u_x3783_ 1
     x965 c_u_x3784_ 1
     x965 c_u_x3785_ 1
     x965 c_u_x3786_ 1
     x965 c_u_x3815_ 1
     x966 c_e_x2539_ -1
     x966 c_u_x2650_ -1
     x966 c_u_x3739_ 1
     x966 c_u_x3765_ 1
     x966 c_u_x3766_ 1
     x966 c_u_x3769_ 1
     x966 c_u_x3770_ 1
     x966 c_u_x3774_ 1
     x966 c_u_x3775_ 1
     x966 c_u_x3776_ 1
     x966 c_u_x3779_ 1
     x966 c_u_x3780_ 1
     x966 c_u_x3781_ 1
     x966 c_u_x3782_ 1
     x966 c_u_x3783_ 1
     x966 c_u_x3784_ 1
     x966 c_u_x3785_ 1
     x966 c_u_x3786_ 1
     x966 c_u_x3949_ 1
     x967 c_e_x2539_ -1
     x967 c_u_x2651_ -1
     x967 c_u_x3740_ 1
     x967 c_u_x3766_ 1
     x967 c_u_x3770_ 1
     x967 c_u_x3775_ 1
     x967 c_u_x3776_ 1
     x967 c_u_x3780_ 1
     x967 c_u_x3781_ 1
     x967 c_u_x3782_ 1
     x967 c_u_x3783_ 1
     x967 c_u_x3784_ 1
     x967 c_u_x3785_ 1
     x967 c_u_x3786_ 1
     x968 c_e_x2539_ -1
     x968 c_u_x2652_ -1
     x968 c_u_x3741_ 1
     x968 c_u_x3776_ 1
     x968 c_u_x3777_ 1
     x968 c_u_x3781_ 1
     x968 c_u_x3782_ 1
     x968 c_u_x3783_ 1
     x968 c_u_x3784_ 1
     x968 c_u_x3785_ 1
     x968 c_u_x3786_ 1
     x969 c_e_x2539_ -1
     x969 c_u_x2653_ -1
     x969 c_u_x3742_ 1
     x969 c_u_x3771_ 1
     x969 c_u_x3777_ 1
     x969 c_u_x3778_ 1
     x969 c_u_x3782_ 1
     x969 c_u_x3783_ 1
     x969 c_u_x3784_ 1
     x969 c_u_x3785_ 1
     x969 c_u_x3786_ 1
     x970 c_e_x2539_ -1
     x970 c_u_x2654_ -1
     x970 c_u_x3743_ 1
     x970 c_u_x3763_ 1
     x970 c_u_x3767_ 1
     x970 c_u_x3771_ 1
     x970 c_u_x3772_ 1
     x970 c_u_x3777_ 1
     x970 c_u_x3778_ 1
     x970 c_u_x3779_ 1
     x970 c_u_x3783_ 1
     x970 c_u_x3784_ 1
     x970 c_u_x3785_ 1
     x970 c_u_x3786_ 1
     x971 c_e_x2539_ -1
     x971 c_u_x2656_ -1
     x971 c_u_x3744_ 1
     x971 c_u_x3763_ 1
     x971 c_u_x3764_ 1
     x971 c_u_x3767_ 1
     x971 c_u_x3768_ 1
     x971 c_u_x3771_ 1
     x971 c_u_x3772_ 1
     x971 c_u_x3773_ 1
     x971 c_u_x3777_ 1
     x971 c_u_x3778_ 1
     x971 c_u_x3779_ 1
     x971 c_u_x3780_ 1
     x971 c_u_x3783_ 1
     x971 c_u_x3784_ 1
     x971 c_u_x3785_ 1
     x971 c_u_x3786_ 1
     x971 c_u_x3815_ 1
     x972 c_e_x2539_ -1
     x972 c_u_x2660_ -1
     x972 c_u_x3745_ 1
     x972 c_u_x3757_ 1
     x972 c_u_x3764_ 1
     x972 c_u_x3765_ 1
     x972 c_u_x3766_ 1
     x972 c_u_x3769_ 1
     x972 c_u_x3770_ 1
     x972 c_u_x3774_ 1
     x972 c_u_x3775_ 1
     x972 c_u_x3776_ 1
     x972 c_u_x3780_ 1
     x972 c_u_x3781_ 1
     x972 c_u_x3782_ 1
     x972 c_u_x3784_ 1
     x972 c_u_x3785_ 1
     x972 c_u_x3786_ 1
     x973 c_e_x2539_ -1
     x973 c_u_x2662_ -1
     x973 c_u_x3746_ 1
     x973 c_u_x3765_ 1
     x973 c_u_x3766_ 1
     x973 c_u_x3770_ 1
     x973 c_u_x3775_ 1
     x973 c_u_x3776_ 1
     x973 c_u_x3781_ 1
     x973 c_u_x3782_ 1
     x973 c_u_x3785_ 1
     x973 c_u_x3786_ 1
     x974 c_e_x2539_ -1
     x974 c_u_x2664_ -1
     x974 c_u_x3747_ 1
     x974 c_u_x3766_ 1
     x974 c_u_x3776_ 1
     x974 c_u_x3782_ 1
     x974 c_u_x3786_ 1
     x975 c_e_x2539_ -1
     x975 c_u_x2666_ -1
     x975 c_u_x3748_ 1
     x975 c_u_x3763_ 1
     x975 c_u_x3771_ 1
     x975 c_u_x3777_ 1
     x975 c_u_x3783_ 1
     x976 c_e_x2539_ -1
     x976 c_u_x2668_ -1
     x976 c_u_x3749_ 1
     x976 c_u_x3763_ 1
     x976 c_u_x3764_ 1
     x976 c_u_x3767_ 1
     x976 c_u_x3771_ 1
     x976 c_u_x3772_ 1
     x976 c_u_x3777_ 1
     x976 c_u_x3778_ 1
     x976 c_u_x3783_ 1
     x976 c_u_x3784_ 1
     x977 c_e_x2539_ -1
     x977 c_u_x2670_ -1
     x977 c_u_x3750_ 1
     x977 c_u_x3758_ 1
     x977 c_u_x3763_ 1
     x977 c_u_x3764_ 1
     x977 c_u_x3765_ 1
     x977 c_u_x3767_ 1
     x977 c_u_x3768_ 1
     x977 c_u_x3771_ 1
     x977 c_u_x3772_ 1
     x977 c_u_x3773_ 1
     x977 c_u_x3777_ 1
     x977 c_u_x3778_ 1
     x977 c_u_x3779_ 1
     x977 c_u_x3783_ 1
     x977 c_u_x3784_ 1
     x977 c_u_x3785_ 1
     x978 c_e_x2539_ -1
     x978 c_u_x2680_ -1
     x978 c_u_x3751_ 1
     x978 c_u_x3759_ 1
     x978 c_u_x3763_ 1
     x978 c_u_x3764_ 1
     x978 c_u_x3765_ 1
     x978 c_u_x3766_ 1
     x978 c_u_x3769_ 1
     x978 c_u_x3770_ 1
     x978 c_u_x3775_ 1
     x978 c_u_x3776_ 1
     x978 c_u_x3781_ 1
     x978 c_u_x3782_ 1
     x978 c_u_x3786_ 1
     x979 c_e_x2539_ -1
     x979 c_u_x2682_ -1
     x979 c_u_x2774_ -1
     x979 c_u_x3752_ 1
     x979 c_u_x3763_ 1
     x979 c_u_x3764_ 1
     x979 c_u_x3765_ 1
     x979 c_u_x3766_ 1
     x979 c_u_x3770_ 1
     x979 c_u_x3776_ 1
     x979 c_u_x3782_ 1
     x980 c_e_x2539_ -1
     x980 c_u_x2684_ -1
     x980 c_u_x3753_ 1
     x980 c_u_x3763_ 1
     x980 c_u_x3764_ 1
     x980 c_u_x3765_ 1
     x980 c_u_x3766_ 1
     x980 c_u_x3767_ 1
     x980 c_u_x3771_ 1
     x980 c_u_x3777_ 1
     x981 c_e_x2539_ -1
     x981 c_u_x2686_ -1
     x981 c_u_x2752_ -1
     x981 c_u_x3754_ 1
     x981 c_u_x3760_ 1
     x981 c_u_x3763_ 1
     x981 c_u_x3764_ 1
     x981 c_u_x3765_ 1
     x981 c_u_x3766_ 1
     x981 c_u_x3767_ 1
     x981 c_u_x3768_ 1
     x981 c_u_x3771_ 1
     x981 c_u_x3772_ 1
     x981 c_u_x3777_ 1
     x981 c_u_x3778_ 1
     x981 c_u_x3783_ 1
     x982 c_e_x2539_ -1
     x982 c_u_x2702_ -1
     x982 c_u_x2774_ -1
     x982 c_u_x3755_ 1
     x982 c_u_x3761_ 1
     x982 c_u_x3763_ 1
     x982 c_u_x3764_ 1
     x982 c_u_x3765_ 1
     x982 c_u_x3766_ 1
     x982 c_u_x3767_ 1
     x982 c_u_x3768_ 1
     x982 c_u_x3769_ 1
     x982 c_u_x3770_ 1
     x982 c_u_x3771_ 1
     x982 c_u_x3775_ 1
     x982 c_u_x3776_ 1
     x982 c_u_x3782_ 1
     x983 c_e_x2539_ -1
     x983 c_u_x2704_ -1
     x983 c_u_x2740_ -1
     x983 c_u_x3756_ 1
     x983 c_u_x3762_ 1
     x983 c_u_x3763_ 1
     x983 c_u_x3764_ 1
     x983 c_u_x3765_ 1
     x983 c_u_x3766_ 1
     x983 c_u_x3767_ 1
     x983 c_u_x3768_ 1
     x983 c_u_x3769_ 1
     x983 c_u_x3770_ 1
     x983 c_u_x3771_ 1
     x983 c_u_x3772_ 1
     x983 c_u_x3776_ 1
     x983 c_u_x3777_ 1
     x984 c_e_x2541_ -1
     x984 c_u_x2635_ -1
     x984 c_u_x3763_ 1
     x984 c_u_x3797_ 1
     x984 c_u_x3801_ 1
     x984 c_u_x3802_ 1
     x984 c_u_x3803_ 1
     x984 c_u_x3804_ 1
     x984 c_u_x3805_ 1
     x984 c_u_x3806_ 1
     x984 c_u_x3807_ 1
     x984 c_u_x3808_ 1
     x984 c_u_x3809_ 1
     x984 c_u_x3810_ 1
     x984 c_u_x3811_ 1
     x984 c_u_x3812_ 1
     x984 c_u_x3813_ 1
     x984 c_u_x3814_ 1
     x984 c_u_x3930_ 1
     x984 c_u_x3931_ 1
     x984 c_u_x3934_ 1
     x984 c_u_x3935_ 1
     x984 c_u_x3936_ 1
     x984 c_u_x3937_ 1
     x984 c_u_x3938_ 1
     x984 c_u_x3939_ 1
     x984 c_u_x3940_ 1
     x984 c_u_x3941_ 1
     x984 c_u_x3942_ 1
     x984 c_u_x3943_ 1
     x984 c_u_x3944_ 1
     x984 c_u_x3945_ 1
     x984 c_u_x3946_ 1
     x984 c_u_x3947_ 1
     x984 c_u_x3948_ 1
     x984 c_u_x3976_ 1
     x984 c_u_x3977_ 1
     x984 c_u_x3978_ 1
     x984 c_u_x3979_ 1
     x985 c_e_x2541_ -1
     x985 c_u_x2636_ -1
     x985 c_u_x2770_ -1
     x985 c_u_x3764_ 1
     x985 c_u_x3798_ 1
     x985 c_u_x3802_ 1
     x985 c_u_x3803_ 1
     x985 c_u_x3804_ 1
     x985 c_u_x3805_ 1
     x985 c_u_x3806_ 1
     x985 c_u_x3807_ 1
     x985 c_u_x3808_ 1
     x985 c_u_x3809_ 1
     x985 c_u_x3810_ 1
     x985 c_u_x3811_ 1
     x985 c_u_x3812_ 1
     x985 c_u_x3813_ 1
     x985 c_u_x3814_ 1
     x985 c_u_x3931_ 1
     x985 c_u_x3935_ 1
     x985 c_u_x3936_ 1
     x985 c_u_x3937_ 1
     x985 c_u_x3938_ 1
     x985 c_u_x3939_ 1
     x985 c_u_x3940_ 1
     x985 c_u_x3941_ 1
     x985 c_u_x3942_ 1
     x985 c_u_x3943_ 1
     x985 c_u_x3944_ 1
     x985 c_u_x3945_ 1
     x985 c_u_x3946_ 1
     x985 c_u_x3947_ 1
     x985 c_u_x3948_ 1
     x985 c_u_x3979_ 1
     x986 c_e_x2541_ -1
     x986 c_u_x2637_ -1
     x986 c_u_x3765_ 1
     x986 c_u_x3793_ 1
     x986 c_u_x3798_ 1
     x986 c_u_x3799_ 1
     x986 c_u_x3803_ 1
     x986 c_u_x3804_ 1
     x986 c_u_x3805_ 1
     x986 c_u_x3806_ 1
     x986 c_u_x3807_ 1
     x986 c_u_x3808_ 1
     x986 c_u_x3809_ 1
     x986 c_u_x3810_ 1
     x986 c_u_x3811_ 1
     x986 c_u_x3812_ 1
     x986 c_u_x3813_ 1
     x986 c_u_x3814_ 1
     x986 c_u_x3844_ 1
     x986 c_u_x3932_ 1
     x986 c_u_x3936_ 1
     x986 c_u_x3937_ 1
     x986 c_u_x3938_ 1
     x986 c_u_x3939_ 1
     x986 c_u_x3940_ 1
     x986 c_u_x3941_ 1
     x986 c_u_x3942_ 1
     x986 c_u_x3943_ 1
     x986 c_u_x3944_ 1
     x986 c_u_x3945_ 1
     x986 c_u_x3946_ 1
     x986 c_u_x3947_ 1
     x986 c_u_x3948_ 1
     x987 c_e_x2541_ -1
     x987 c_u_x2638_ -1
     x987 c_u_x2761_ -1
     x987 c_u_x3766_ 1
     x987 c_u_x3793_ 1
     x987 c_u_x3794_ 1
     x987 c_u_x3798_ 1
     x987 c_u_x3799_ 1
     x987 c_u_x3800_ 1
     x987 c_u_x3803_ 1
     x987 c_u_x3804_ 1
     x987 c_u_x3805_ 1
     x987 c_u_x3806_ 1
     x987 c_u_x3807_ 1
     x987 c_u_x3808_ 1
     x987 c_u_x3809_ 1
     x987 c_u_x3810_ 1
     x987 c_u_x3811_ 1
     x987 c_u_x3812_ 1
     x987 c_u_x3813_ 1
     x987 c_u_x3814_ 1
     x987 c_u_x3842_ 1
     x987 c_u_x3843_ 1
     x987 c_u_x3844_ 1
     x987 c_u_x3845_ 1
     x987 c_u_x3927_ 1
     x987 c_u_x3932_ 1
     x987 c_u_x3933_ 1
     x987 c_u_x3937_ 1
     x987 c_u_x3938_ 1
     x987 c_u_x3939_ 1
     x987 c_u_x3940_ 1
     x987 c_u_x3941_ 1
     x987 c_u_x3942_ 1
     x987 c_u_x3943_ 1
     x987 c_u_x3944_ 1
     x987 c_u_x3945_ 1
     x987 c_u_x3946_ 1
     x987 c_u_x3947_ 1
     x987 c_u_x3948_ 1
     x988 c_e_x2541_ -1
     x988 c_u_x2651_ -1
     x988 c_u_x3767_ 1
     x988 c_u_x3797_ 1
     x988 c_u_x3802_ 1
     x988 c_u_x3806_ 1
     x988 c_u_x3807_ 1
     x988 c_u_x3808_ 1
     x988 c_u_x3809_ 1
     x988 c_u_x3810_ 1
     x988 c_u_x3811_ 1
     x988 c_u_x3812_ 1
     x988 c_u_x3813_ 1
     x988 c_u_x3814_ 1
     x988 c_u_x3930_ 1
     x988 c_u_x3931_ 1
     x988 c_u_x3935_ 1
     x988 c_u_x3936_ 1
     x988 c_u_x3939_ 1
     x988 c_u_x3940_ 1
     x988 c_u_x3941_ 1
     x988 c_u_x3942_ 1
     x988 c_u_x3943_ 1
     x988 c_u_x3944_ 1
     x988 c_u_x3945_ 1
     x988 c_u_x3946_ 1
     x988 c_u_x3947_ 1
     x988 c_u_x3948_ 1
     x988 c_u_x3979_ 1
     x989 c_e_x2541_ -1
     x989 c_u_x2652_ -1
     x989 c_u_x3768_ 1
     x989 c_u_x3803_ 1
     x989 c_u_x3807_ 1
     x989 c_u_x3808_ 1
     x989 c_u_x3809_ 1
     x989 c_u_x3810_ 1
     x989 c_u_x3811_ 1
     x989 c_u_x3812_ 1
     x989 c_u_x3813_ 1
     x989 c_u_x3814_ 1
     x989 c_u_x3931_ 1
     x989 c_u_x3936_ 1
     x989 c_u_x3940_ 1
     x989 c_u_x3941_ 1
     x989 c_u_x3942_ 1
     x989 c_u_x3943_ 1
     x989 c_u_x3944_ 1
     x989 c_u_x3945_ 1
     x989 c_u_x3946_ 1
     x989 c_u_x3947_ 1
     x989 c_u_x3948_ 1
     x990 c_e_x2541_ -1
     x990 c_u_x2653_ -1
     x990 c_u_x3769_ 1
     x990 c_u_x3793_ 1
     x990 c_u_x3798_ 1
     x990 c_u_x3803_ 1
     x990 c_u_x3804_ 1
     x990 c_u_x3808_ 1
     x990 c_u_x3809_ 1
     x990 c_u_x3810_ 1
     x990 c_u_x3811_ 1
     x990 c_u_x3812_ 1
     x990 c_u_x3813_ 1
     x990 c_u_x3814_ 1
     x990 c_u_x3937_ 1
     x990 c_u_x3941_ 1
     x990 c_u_x3942_ 1
     x990 c_u_x3943_ 1
     x990 c_u_x3944_ 1
     x990 c_u_x3945_ 1
     x990 c_u_x3946_ 1
     x990 c_u_x3947_ 1
     x990 c_u_x3948_ 1
     x991 c_e_x2541_ -1
     x991 c_u_x2654_ -1
     x991 c_u_x3770_ 1
     x991 c_u_x3793_ 1
     x991 c_u_x3794_ 1
     x991 c_u_x3798_ 1
     x991 c_u_x3799_ 1
     x991 c_u_x3803_ 1
     x991 c_u_x3804_ 1
     x991 c_u_x3805_ 1
     x991 c_u_x3808_ 1
     x991 c_u_x3809_ 1
     x991 c_u_x3810_ 1
     x991 c_u_x3811_ 1
     x991 c_u_x3812_ 1
     x991 c_u_x3813_ 1
     x991 c_u_x3814_ 1
     x991 c_u_x3844_ 1
     x991 c_u_x3927_ 1
     x991 c_u_x3932_ 1
     x991 c_u_x3937_ 1
     x991 c_u_x3938_ 1
     x991 c_u_x3942_ 1
     x991 c_u_x3943_ 1
     x991 c_u_x3944_ 1
     x991 c_u_x3945_ 1
     x991 c_u_x3946_ 1
     x991 c_u_x3947_ 1
     x991 c_u_x3948_ 1
     x992 c_e_x2541_ -1
     x992 c_u_x2660_ -1
     x992 c_u_x3771_ 1
     x992 c_u_x3791_ 1
     x992 c_u_x3792_ 1
     x992 c_u_x3796_ 1
     x992 c_u_x3797_ 1
     x992 c_u_x3801_ 1
     x992 c_u_x3802_ 1
     x992 c_u_x3806_ 1
     x992 c_u_x3807_ 1
     x992 c_u_x3810_ 1
     x992 c_u_x3811_ 1
     x992 c_u_x3812_ 1
     x992 c_u_x3813_ 1
     x992 c_u_x3814_ 1
     x992 c_u_x3925_ 1
     x992 c_u_x3926_ 1
     x992 c_u_x3929_ 1
     x992 c_u_x3930_ 1
     x992 c_u_x3931_ 1
     x992 c_u_x3934_ 1
     x992 c_u_x3935_ 1
     x992 c_u_x3936_ 1
     x992 c_u_x3939_ 1
     x992 c_u_x3940_ 1
     x992 c_u_x3941_ 1
     x992 c_u_x3943_ 1
     x992 c_u_x3944_ 1
     x992 c_u_x3945_ 1
     x992 c_u_x3946_ 1
     x992 c_u_x3947_ 1
     x992 c_u_x3948_ 1
     x992 c_u_x3976_ 1
     x992 c_u_x3979_ 1
     x993 c_e_x2541_ -1
     x993 c_u_x2662_ -1
     x993 c_u_x3772_ 1
     x993 c_u_x3792_ 1
     x993 c_u_x3797_ 1
     x993 c_u_x3802_ 1
     x993 c_u_x3807_ 1
     x993 c_u_x3811_ 1
     x993 c_u_x3812_ 1
     x993 c_u_x3813_ 1
     x993 c_u_x3814_ 1
     x993 c_u_x3926_ 1
     x993 c_u_x3930_ 1
     x993 c_u_x3931_ 1
     x993 c_u_x3935_ 1
     x993 c_u_x3936_ 1
     x993 c_u_x3940_ 1
     x993 c_u_x3941_ 1
     x993 c_u_x3944_ 1
     x993 c_u_x3945_ 1
     x993 c_u_x3946_ 1
     x993 c_u_x3947_ 1
     x993 c_u_x3948_ 1
     x994 c_e_x2541_ -1
     x994 c_u_x2664_ -1
     x994 c_u_x3773_ 1
     x994 c_u_x3808_ 1
     x994 c_u_x3812_ 1
     x994 c_u_x3813_ 1
     x994 c_u_x3814_ 1
     x994 c_u_x3931_ 1
     x994 c_u_x3936_ 1
     x994 c_u_x3941_ 1
     x994 c_u_x3945_ 1
     x994 c_u_x3946_ 1
     x994 c_u_x3947_ 1
     x994 c_u_x3948_ 1
     x995 c_e_x2541_ -1
     x995 c_u_x2666_ -1
     x995 c_u_x3774_ 1
     x995 c_u_x3793_ 1
     x995 c_u_x3798_ 1
     x995 c_u_x3803_ 1
     x995 c_u_x3808_ 1
     x995 c_u_x3809_ 1
     x995 c_u_x3813_ 1
     x995 c_u_x3814_ 1
     x995 c_u_x3942_ 1
     x995 c_u_x3946_ 1
     x995 c_u_x3947_ 1
     x995 c_u_x3948_ 1
     x996 c_e_x2541_ -1
     x996 c_u_x2668_ -1
     x996 c_u_x3775_ 1
     x996 c_u_x3791_ 1
     x996 c_u_x3793_ 1
     x996 c_u_x3794_ 1
     x996 c_u_x3798_ 1
     x996 c_u_x3799_ 1
     x996 c_u_x3803_ 1
     x996 c_u_x3804_ 1
     x996 c_u_x3808_ 1
     x996 c_u_x3809_ 1
     x996 c_u_x3810_ 1
     x996 c_u_x3813_ 1
     x996 c_u_x3814_ 1
     x996 c_u_x3925_ 1
     x996 c_u_x3927_ 1
     x996 c_u_x3932_ 1
     x996 c_u_x3937_ 1
     x996 c_u_x3942_ 1
     x996 c_u_x3943_ 1
     x996 c_u_x3947_ 1
     x996 c_u_x3948_ 1
     x997 c_e_x2541_ -1
     x997 c_u_x2670_ -1
     x997 c_u_x3776_ 1
     x997 c_u_x3791_ 1
     x997 c_u_x3792_ 1
     x997 c_u_x3793_ 1
     x997 c_u_x3794_ 1
     x997 c_u_x3795_ 1
     x997 c_u_x3798_ 1
     x997 c_u_x3799_ 1
     x997 c_u_x3800_ 1
     x997 c_u_x3803_ 1
     x997 c_u_x3804_ 1
     x997 c_u_x3805_ 1
     x997 c_u_x3808_ 1
     x997 c_u_x3809_ 1
     x997 c_u_x3810_ 1
     x997 c_u_x3811_ 1
     x997 c_u_x3813_ 1
     x997 c_u_x3814_ 1
     x997 c_u_x3842_ 1
     x997 c_u_x3844_ 1
     x997 c_u_x3925_ 1
     x997 c_u_x3926_ 1
     x997 c_u_x3927_ 1
     x997 c_u_x3928_ 1
     x997 c_u_x3932_ 1
     x997 c_u_x3933_ 1
     x997 c_u_x3937_ 1
     x997 c_u_x3938_ 1
     x997 c_u_x3942_ 1
     x997 c_u_x3943_ 1
     x997 c_u_x3944_ 1
     x997 c_u_x3947_ 1
     x997 c_u_x3948_ 1
     x998 c_e_x2541_ -1
     x998 c_u_x2678_ -1
     x998 c_u_x3777_ 1
     x998 c_u_x3787_ 1
     x998 c_u_x3791_ 1
     x998 c_u_x3792_ 1
     x998 c_u_x3795_ 1
     x998 c_u_x3796_ 1
     x998 c_u_x3797_ 1
     x998 c_u_x3801_ 1
     x998 c_u_x3802_ 1
     x998 c_u_x3806_ 1
     x998 c_u_x3807_ 1
     x998 c_u_x3811_ 1
     x998 c_u_x3812_ 1
     x998 c_u_x3813_ 1
     x998 c_u_x3814_ 1
     x998 c_u_x3925_ 1
     x998 c_u_x3926_ 1
     x998 c_u_x3928_ 1
     x998 c_u_x3929_ 1
     x998 c_u_x3930_ 1
     x998 c_u_x3931_ 1
     x998 c_u_x3934_ 1
     x998 c_u_x3935_ 1
     x998 c_u_x3936_ 1
     x998 c_u_x3939_ 1
     x998 c_u_x3940_ 1
     x998 c_u_x3941_ 1
     x998 c_u_x3944_ 1
     x998 c_u_x3945_ 1
     x998 c_u_x3946_ 1
     x998 c_u_x3947_ 1
     x998 c_u_x3948_ 1
     x998 c_u_x3976_ 1
     x999 c_e_x2541_ -1
     x999 c_u_x2680_ -1
     x999 c_u_x3778_ 1
     x999 c_u_x3791_ 1
     x999 c_u_x3792_ 1
     x999 c_u_x3796_ 1
     x999 c_u_x3797_ 1
     x999 c_u_x3802_ 1
     x999 c_u_x3807_ 1
     x999 c_u_x3812_ 1
     x999 c_u_x3814_ 1
     x999 c_u_x3925_ 1
     x999 c_u_x3926_ 1
     x999 c_u_x3929_ 1
     x999 c_u_x3930_ 1
     x999 c_u_x3931_ 1
     x999 c_u_x3935_ 1
     x999 c_u_x3936_ 1
     x999 c_u_x3940_ 1
     x999 c_u_x3941_ 1
     x999 c_u_x3945_ 1
     x999 c_u_x3946_ 1
     x999 c_u_x3948_ 1
     x1000 c_e_x2541_ -1
     x1000 c_u_x2682_ -1
     x1000 c_u_x2774_ -1
     x1000 c_u_x3779_ 1
     x1000 c_u_x3791_ 1
     x1000 c_u_x3792_ 1
     x1000 c_u_x3793_ 1
     x1000 c_u_x3797_ 1
     x1000 c_u_x3925_ 1
     x1000 c_u_x3926_ 1
     x1000 c_u_x3930_ 1
     x1000 c_u_x3931_ 1
     x1000 c_u_x3936_ 1
     x1000 c_u_x3941_ 1
     x1000 c_u_x3946_ 1
     x1001 c_e_x2541_ -1
     x1001 c_u_x2684_ -1
     x1001 c_u_x3780_ 1
     x1001 c_u_x3791_ 1
     x1001 c_u_x3792_ 1
     x1001 c_u_x3793_ 1
     x1001 c_u_x3794_ 1
     x1001 c_u_x3798_ 1
     x1001 c_u_x3803_ 1
     x1001 c_u_x3808_ 1
     x1001 c_u_x3925_ 1
     x1001 c_u_x3926_ 1
     x1001 c_u_x3927_ 1
     x1001 c_u_x3931_ 1
     x1002 c_e_x2541_ -1
     x1002 c_u_x2686_ -1
     x1002 c_u_x2752_ -1
     x1002 c_u_x3781_ 1
     x1002 c_u_x3791_ 1
     x1002 c_u_x3792_ 1
     x1002 c_u_x3793_ 1
     x1002 c_u_x3794_ 1
     x1002 c_u_x3795_ 1
     x1002 c_u_x3798_ 1
     x1002 c_u_x3799_ 1
     x1002 c_u_x3803_ 1
     x1002 c_u_x3804_ 1
     x1002 c_u_x3808_ 1
     x1002 c_u_x3809_ 1
     x1002 c_u_x3813_ 1
     x1002 c_u_x3925_ 1
     x1002 c_u_x3926_ 1
     x1002 c_u_x3927_ 1
     x1002 c_u_x3928_ 1
     x1002 c_u_x3932_ 1
     x1002 c_u_x3937_ 1
     x1002 c_u_x3942_ 1
     x1002 c_u_x3947_ 1
     x1003 c_e_x2541_ -1
     x1003 c_u_x2688_ -1
     x1003 c_u_x2767_ -1
     x1003 c_u_x3782_ 1
     x1003 c_u_x3788_ 1
     x1003 c_u_x3791_ 1
     x1003 c_u_x3792_ 1
     x1003 c_u_x3793_ 1
     x1003 c_u_x3794_ 1
     x1003 c_u_x3795_ 1
     x1003 c_u_x3796_ 1
     x1003 c_u_x3798_ 1
     x1003 c_u_x3799_ 1
     x1003 c_u_x3800_ 1
     x1003 c_u_x3803_ 1
     x1003 c_u_x3804_ 1
     x1003 c_u_x3805_ 1
     x1003 c_u_x3808_ 1
     x1003 c_u_x3809_ 1
     x1003 c_u_x3810_ 1
     x1003 c_u_x3813_ 1
     x1003 c_u_x3814_ 1
     x1003 c_u_x3842_ 1
     x1003 c_u_x3925_ 1
     x1003 c_u_x3926_ 1
     x1003 c_u_x3927_ 1
     x1003 c_u_x3928_ 1
     x1003 c_u_x3929_ 1
     x1003 c_u_x3932_ 1
     x1003 c_u_x3933_ 1
     x1003 c_u_x3937_ 1
     x1003 c_u_x3938_ 1
     x1003 c_u_x3942_ 1
     x1003 c_u_x3943_ 1
     x1003 c_u_x3947_ 1
     x1003 c_u_x3948_ 1
     x1004 c_e_x2541_ -1
     x1004 c_u_x2700_ -1
     x1004 c_u_x3783_ 1
     x1004 c_u_x3789_ 1
     x1004 c_u_x3791_ 1
     x1004 c_u_x3792_ 1
     x1004 c_u_x3793_ 1
     x1004 c_u_x3794_ 1
     x1004 c_u_x3795_ 1
     x1004 c_u_x3796_ 1
     x1004 c_u_x3797_ 1
     x1004 c_u_x3801_ 1
     x1004 c_u_x3802_ 1
     x1004 c_u_x3807_ 1
     x1004 c_u_x3812_ 1
     x1004 c_u_x3925_ 1
     x1004 c_u_x3926_ 1
     x1004 c_u_x3927_ 1
     x1004 c_u_x3928_ 1
     x1004 c_u_x3929_ 1
     x1004 c_u_x3930_ 1
     x1004 c_u_x3931_ 1
     x1004 c_u_x3934_ 1
     x1004 c_u_x3935_ 1
     x1004 c_u_x3936_ 1
     x1004 c_u_x3940_ 1
     x1004 c_u_x3941_ 1
     x1004 c_u_x3945_ 1
     x1004 c_u_x3946_ 1
     x1005 c_e_x2541_ -1
     x1005 c_u_x2702_ -1
     x1005 c_u_x2774_ -1
     x1005 c_u_x3784_ 1
     x1005 c_u_x3791_ 1
     x1005 c_u_x3792_ 1
     x1005 c_u_x3793_ 1
     x1005 c_u_x3794_ 1
     x1005 c_u_x3795_ 1
     x1005 c_u_x3796_ 1
     x1005 c_u_x3797_ 1
     x1005 c_u_x3798_ 1
     x1005 c_u_x3802_ 1
     x1005 c_u_x3925_ 1
     x1005 c_u_x3926_ 1
     x1005 c_u_x3927_ 1
     x1005 c_u_x3928_ 1
     x1005 c_u_x3929_ 1
     x1005 c_u_x3930_ 1
     x1005 c_u_x3931_ 1
     x1005 c_u_x3935_ 1
     x1005 c_u_x3936_ 1
     x1005 c_u_x3941_ 1
     x1005 c_u_x3946_ 1
     x1006 c_e_x2541_ -1
     x1006 c_u_x2704_ -1
     x1006 c_u_x2740_ -1
     x1006 c_u_x3785_ 1
     x1006 c_u_x3791_ 1
     x1006 c_u_x3792_ 1
     x1006 c_u_x3793_ 1
     x1006 c_u_x3794_ 1
     x1006 c_u_x3795_ 1
     x1006 c_u_x3796_ 1
     x1006 c_u_x3797_ 1
     x1006 c_u_x3798_ 1
     x1006 c_u_x3799_ 1
     x1006 c_u_x3803_ 1
     x1006 c_u_x3808_ 1
     x1006 c_u_x3925_ 1
     x1006 c_u_x3926_ 1
     x1006 c_u_x3927_ 1
     x1006 c_u_x3928_ 1
     x1006 c_u_x3929_ 1
     x1006 c_u_x3930_ 1
     x1006 c_u_x3931_ 1
     x1006 c_u_x3932_ 1
     x1006 c_u_x3936_ 1
     x1007 c_e_x2541_ -1
     x1007 c_u_x2706_ -1
     x1007 c_u_x2746_ -1
     x1007 c_u_x2752_ -1
     x1007 c_u_x3786_ 1
     x1007 c_u_x3790_ 1
     x1007 c_u_x3791_ 1
     x1007 c_u_x3792_ 1
     x1007 c_u_x3793_ 1
     x1007 c_u_x3794_ 1
     x1007 c_u_x3795_ 1
     x1007 c_u_x3796_ 1
     x1007 c_u_x3797_ 1
     x1007 c_u_x3798_ 1
     x1007 c_u_x3799_ 1
     x1007 c_u_x3800_ 1
     x1007 c_u_x3803_ 1
     x1007 c_u_x3804_ 1
     x1007 c_u_x3808_ 1
     x1007 c_u_x3809_ 1
     x1007 c_u_x3925_ 1
     x1007 c_u_x3926_ 1
     x1007 c_u_x3927_ 1
     x1007 c_u_x3928_ 1
     x1007 c_u_x3929_ 1
     x1007 c_u_x3930_ 1
     x1007 c_u_x3931_ 1
     x1007 c_u_x3932_ 1
     x1007 c_u_x3933_ 1
     x1007 c_u_x3937_ 1
     x1007 c_u_x3942_ 1
     x1008 c_e_x2543_ -1
     x1008 c_u_x2636_ -1
     x1008 c_u_x2770_ -1
     x1008 c_u_x3791_ 1
     x1008 c_u_x3822_ 1
     x1008 c_u_x3826_ 1
     x1008 c_u_x3827_ 1
     x1008 c_u_x3828_ 1
     x1008 c_u_x3829_ 1
     x1008 c_u_x3830_ 1
     x1008 c_u_x3831_ 1
     x1008 c_u_x3832_ 1
     x1008 c_u_x3833_ 1
     x1008 c_u_x3834_ 1
     x1008 c_u_x3835_ 1
     x1008 c_u_x3836_ 1
     x1008 c_u_x3837_ 1
     x1008 c_u_x3838_ 1
     x1008 c_u_x3839_ 1
     x1008 c_u_x3840_ 1
     x1008 c_u_x3841_ 1
     x1008 c_u_x3870_ 1
     x1009 c_e_x2543_ -1
     x1009 c_u_x2637_ -1
     x1009 c_u_x3792_ 1
     x1009 c_u_x3818_ 1
     x1009 c_u_x3822_ 1
     x1009 c_u_x3823_ 1
     x1009 c_u_x3827_ 1
     x1009 c_u_x3828_ 1
     x1009 c_u_x3829_ 1
     x1009 c_u_x3830_ 1
     x1009 c_u_x3831_ 1
     x1009 c_u_x3832_ 1
     x1009 c_u_x3833_ 1
     x1009 c_u_x3834_ 1
     x1009 c_u_x3835_ 1
     x1009 c_u_x3836_ 1
     x1009 c_u_x3837_ 1
     x1009 c_u_x3838_ 1
     x1009 c_u_x3839_ 1
     x1009 c_u_x3840_ 1
     x1009 c_u_x3841_ 1
     x1009 c_u_x3869_ 1
     x1009 c_u_x3870_ 1
     x1009 c_u_x3871_ 1
     x1010 c_e_x2543_ -1
     x1010 c_u_x2650_ -1
     x1010 c_u_x3793_ 1
     x1010 c_u_x3821_ 1
     x1010 c_u_x3825_ 1
     x1010 c_u_x3826_ 1
     x1010 c_u_x3830_ 1
     x1010 c_u_x3831_ 1
     x1010 c_u_x3832_ 1
     x1010 c_u_x3833_ 1
     x1010 c_u_x3834_ 1
     x1010 c_u_x3835_ 1
     x1010 c_u_x3836_ 1
     x1010 c_u_x3837_ 1
     x1010 c_u_x3838_ 1
     x1010 c_u_x3839_ 1
     x1010 c_u_x3840_ 1
     x1010 c_u_x3841_ 1
     x1011 c_e_x2543_ -1
     x1011 c_u_x2651_ -1
     x1011 c_u_x3794_ 1
     x1011 c_u_x3826_ 1
     x1011 c_u_x3827_ 1
     x1011 c_u_x3831_ 1
     x1011 c_u_x3832_ 1
     x1011 c_u_x3833_ 1
     x1011 c_u_x3834_ 1
     x1011 c_u_x3835_ 1
     x1011 c_u_x3836_ 1
     x1011 c_u_x3837_ 1
     x1011 c_u_x3838_ 1
     x1011 c_u_x3839_ 1
     x1011 c_u_x3840_ 1
     x1011 c_u_x3841_ 1
     x1012 c_e_x2543_ -1
     x1012 c_u_x2652_ -1
     x1012 c_u_x3795_ 1
     x1012 c_u_x3827_ 1
     x1012 c_u_x3828_ 1
     x1012 c_u_x3832_ 1
     x1012 c_u_x3833_ 1
     x1012 c_u_x3834_ 1
     x1012 c_u_x3835_ 1
     x1012 c_u_x3836_ 1
     x1012 c_u_x3837_ 1
     x1012 c_u_x3838_ 1
     x1012 c_u_x3839_ 1
     x1012 c_u_x3840_ 1
     x1012 c_u_x3841_ 1
     x1013 c_e_x2543_ -1
     x1013 c_u_x2653_ -1
     x1013 c_u_x3796_ 1
     x1013 c_u_x3818_ 1
     x1013 c_u_x3822_ 1
     x1013 c_u_x3827_ 1
     x1013 c_u_x3828_ 1
     x1013 c_u_x3829_ 1
     x1013 c_u_x3833_ 1
     x1013 c_u_x3834_ 1
     x1013 c_u_x3835_ 1
     x1013 c_u_x3836_ 1
     x1013 c_u_x3837_ 1
     x1013 c_u_x3838_ 1
     x1013 c_u_x3839_ 1
     x1013 c_u_x3840_ 1
     x1013 c_u_x3841_ 1
     x1013 c_u_x3870_ 1
     x1014 c_e_x2543_ -1
     x1014 c_u_x2654_ -1
     x1014 c_u_x3797_ 1
     x1014 c_u_x3818_ 1
     x1014 c_u_x3819_ 1
     x1014 c_u_x3822_ 1
     x1014 c_u_x3823_ 1
     x1014 c_u_x3827_ 1
     x1014 c_u_x3828_ 1
     x1014 c_u_x3829_ 1
     x1014 c_u_x3830_ 1
     x1014 c_u_x3833_ 1
     x1014 c_u_x3834_ 1
     x1014 c_u_x3835_ 1
     x1014 c_u_x3836_ 1
     x1014 c_u_x3837_ 1
     x1014 c_u_x3838_ 1
     x1014 c_u_x3839_ 1
     x1014 c_u_x3840_ 1
     x1014 c_u_x3841_ 1
     x1014 c_u_x3869_ 1
     x1014 c_u_x3870_ 1
     x1014 c_u_x3871_ 1
     x1015 c_e_x2543_ -1
     x1015 c_u_x2660_ -1
     x1015 c_u_x3798_ 1
     x1015 c_u_x3821_ 1
     x1015 c_u_x3825_ 1
     x1015 c_u_x3826_ 1
     x1015 c_u_x3831_ 1
     x1015 c_u_x3832_ 1
     x1015 c_u_x3835_ 1
     x1015 c_u_x3836_ 1
     x1015 c_u_x3837_ 1
     x1015 c_u_x3838_ 1
     x1015 c_u_x3839_ 1
     x1015 c_u_x3840_ 1
     x1015 c_u_x3841_ 1
     x1016 c_e_x2543_ -1
     x1016 c_u_x2662_ -1
     x1016 c_u_x3799_ 1
     x1016 c_u_x3826_ 1
     x1016 c_u_x3832_ 1
     x1016 c_u_x3836_ 1
     x1016 c_u_x3837_ 1
     x1016 c_u_x3838_ 1
     x1016 c_u_x3839_ 1
     x1016 c_u_x3840_ 1
     x1016 c_u_x3841_ 1
     x1017 c_e_x2543_ -1
     x1017 c_u_x2664_ -1
     x1017 c_u_x3800_ 1
     x1017 c_u_x3827_ 1
     x1017 c_u_x3833_ 1
     x1017 c_u_x3837_ 1
     x1017 c_u_x3838_ 1
     x1017 c_u_x3839_ 1
     x1017 c_u_x3840_ 1
     x1017 c_u_x3841_ 1
     x1018 c_e_x2543_ -1
     x1018 c_u_x2666_ -1
     x1018 c_u_x3801_ 1
     x1018 c_u_x3818_ 1
     x1018 c_u_x3822_ 1
     x1018 c_u_x3827_ 1
     x1018 c_u_x3828_ 1
     x1018 c_u_x3833_ 1
     x1018 c_u_x3834_ 1
     x1018 c_u_x3838_ 1
     x1018 c_u_x3839_ 1
     x1018 c_u_x3840_ 1
     x1018 c_u_x3841_ 1
     x1019 c_e_x2543_ -1
     x1019 c_u_x2668_ -1
     x1019 c_u_x3802_ 1
     x1019 c_u_x3818_ 1
     x1019 c_u_x3819_ 1
     x1019 c_u_x3822_ 1
     x1019 c_u_x3823_ 1
     x1019 c_u_x3827_ 1
     x1019 c_u_x3828_ 1
     x1019 c_u_x3829_ 1
     x1019 c_u_x3833_ 1
     x1019 c_u_x3834_ 1
     x1019 c_u_x3835_ 1
     x1019 c_u_x3838_ 1
     x1019 c_u_x3839_ 1
     x1019 c_u_x3840_ 1
     x1019 c_u_x3841_ 1
     x1019 c_u_x3870_ 1
     x1020 c_e_x2543_ -1
     x1020 c_u_x2678_ -1
     x1020 c_u_x3803_ 1
     x1020 c_u_x3820_ 1
     x1020 c_u_x3821_ 1
     x1020 c_u_x3825_ 1
     x1020 c_u_x3826_ 1
     x1020 c_u_x3831_ 1
     x1020 c_u_x3832_ 1
     x1020 c_u_x3836_ 1
     x1020 c_u_x3837_ 1
     x1020 c_u_x3840_ 1
     x1020 c_u_x3841_ 1
     x1021 c_e_x2543_ -1
     x1021 c_u_x2680_ -1
     x1021 c_u_x3804_ 1
     x1021 c_u_x3821_ 1
     x1021 c_u_x3826_ 1
     x1021 c_u_x3832_ 1
     x1021 c_u_x3837_ 1
     x1021 c_u_x3841_ 1
     x1022 c_e_x2543_ -1
     x1022 c_u_x2682_ -1
     x1022 c_u_x2774_ -1
     x1022 c_u_x3805_ 1
     x1022 c_u_x3818_ 1
     x1022 c_u_x3827_ 1
     x1022 c_u_x3838_ 1
     x1023 c_e_x2543_ -1
     x1023 c_u_x2684_ -1
     x1023 c_u_x3806_ 1
     x1023 c_u_x3818_ 1
     x1023 c_u_x3819_ 1
     x1023 c_u_x3822_ 1
     x1023 c_u_x3827_ 1
     x1023 c_u_x3828_ 1
     x1023 c_u_x3833_ 1
     x1023 c_u_x3838_ 1
     x1023 c_u_x3839_ 1
     x1024 c_e_x2543_ -1
     x1024 c_u_x2686_ -1
     x1024 c_u_x2746_ -1
     x1024 c_u_x2752_ -1
     x1024 c_u_x3807_ 1
     x1024 c_u_x3818_ 1
     x1024 c_u_x3819_ 1
     x1024 c_u_x3820_ 1
     x1024 c_u_x3822_ 1
     x1024 c_u_x3823_ 1
     x1024 c_u_x3827_ 1
     x1024 c_u_x3828_ 1
     x1024 c_u_x3829_ 1
     x1024 c_u_x3833_ 1
     x1024 c_u_x3834_ 1
     x1024 c_u_x3838_ 1
     x1024 c_u_x3839_ 1
     x1024 c_u_x3840_ 1
     x1025 c_e_x2543_ -1
     x1025 c_u_x2698_ -1
     x1025 c_u_x2772_ -1
     x1025 c_u_x3808_ 1
     x1025 c_u_x3815_ 1
     x1025 c_u_x3818_ 1
     x1025 c_u_x3819_ 1
     x1025 c_u_x3820_ 1
     x1025 c_u_x3821_ 1
     x1025 c_u_x3824_ 1
     x1025 c_u_x3825_ 1
     x1025 c_u_x3826_ 1
     x1025 c_u_x3831_ 1
     x1025 c_u_x3832_ 1
     x1025 c_u_x3836_ 1
     x1025 c_u_x3837_ 1
     x1025 c_u_x3841_ 1
     x1026 c_e_x2543_ -1
     x1026 c_u_x2700_ -1
     x1026 c_u_x3809_ 1
     x1026 c_u_x3818_ 1
     x1026 c_u_x3819_ 1
     x1026 c_u_x3820_ 1
     x1026 c_u_x3821_ 1
     x1026 c_u_x3825_ 1
     x1026 c_u_x3826_ 1
     x1026 c_u_x3832_ 1
     x1026 c_u_x3837_ 1
     x1027 c_e_x2543_ -1
     x1027 c_u_x2702_ -1
     x1027 c_u_x2774_ -1
     x1027 c_u_x3810_ 1
     x1027 c_u_x3818_ 1
     x1027 c_u_x3819_ 1
     x1027 c_u_x3820_ 1
     x1027 c_u_x3821_ 1
     x1027 c_u_x3822_ 1
     x1027 c_u_x3826_ 1
     x1027 c_u_x3827_ 1
     x1028 c_e_x2543_ -1
     x1028 c_u_x2704_ -1
     x1028 c_u_x2740_ -1
     x1028 c_u_x3811_ 1
     x1028 c_u_x3818_ 1
     x1028 c_u_x3819_ 1
     x1028 c_u_x3820_ 1
     x1028 c_u_x3821_ 1
     x1028 c_u_x3822_ 1
     x1028 c_u_x3823_ 1
     x1028 c_u_x3827_ 1
     x1028 c_u_x3828_ 1
     x1028 c_u_x3833_ 1
     x1028 c_u_x3838_ 1
     x1029 c_e_x2543_ -1
     x1029 c_u_x2706_ -1
     x1029 c_u_x2746_ -1
     x1029 c_u_x2752_ -1
     x1029 c_u_x3812_ 1
     x1029 c_u_x3818_ 1
     x1029 c_u_x3819_ 1
     x1029 c_u_x3820_ 1
     x1029 c_u_x3821_ 1
     x1029 c_u_x3822_ 1
     x1029 c_u_x3823_ 1
     x1029 c_u_x3824_ 1
     x1029 c_u_x3827_ 1
     x1029 c_u_x3828_ 1
     x1029 c_u_x3829_ 1
     x1029 c_u_x3833_ 1
     x1029 c_u_x3834_ 1
     x1029 c_u_x3838_ 1
     x1029 c_u_x3839_ 1
     x1030 c_e_x2543_ -1
     x1030 c_u_x2720_ -1
     x1030 c_u_x2738_ -1
     x1030 c_u_x3813_ 1
     x1030 c_u_x3816_ 1
     x1030 c_u_x3818_ 1
     x1030 c_u_x3819_ 1
     x1030 c_u_x3820_ 1
     x1030 c_u_x3821_ 1
     x1030 c_u_x3822_ 1
     x1030 c_u_x3823_ 1
     x1030 c_u_x3824_ 1
     x1030 c_u_x3825_ 1
     x1030 c_u_x3826_ 1
     x1030 c_u_x3827_ 1
     x1030 c_u_x3828_ 1
     x1030 c_u_x3832_ 1
     x1031 c_e_x2543_ -1
     x1031 c_u_x2722_ -1
     x1031 c_u_x2740_ -1
     x1031 c_u_x2748_ -1
     x1031 c_u_x2765_ -1
     x1031 c_u_x3814_ 1
     x1031 c_u_x3817_ 1
     x1031 c_u_x3818_ 1
     x1031 c_u_x3819_ 1
     x1031 c_u_x3820_ 1
     x1031 c_u_x3821_ 1
     x1031 c_u_x3822_ 1
     x1031 c_u_x3823_ 1
     x1031 c_u_x3824_ 1
     x1031 c_u_x3825_ 1
     x1031 c_u_x3826_ 1
     x1031 c_u_x3827_ 1
     x1031 c_u_x3828_ 1
     x1031 c_u_x3829_ 1
     x1031 c_u_x3833_ 1
     x1031 c_u_x3838_ 1
     x1032 c_e_x2545_ -1
     x1032 c_u_x2650_ -1
     x1032 c_u_x3818_ 1
     x1032 c_u_x3853_ 1
     x1032 c_u_x3857_ 1
     x1032 c_u_x3858_ 1
     x1032 c_u_x3859_ 1
     x1032 c_u_x3860_ 1
     x1032 c_u_x3861_ 1
     x1032 c_u_x3862_ 1
     x1032 c_u_x3863_ 1
     x1032 c_u_x3864_ 1
     x1032 c_u_x3865_ 1
     x1032 c_u_x3866_ 1
     x1032 c_u_x3867_ 1
     x1032 c_u_x3868_ 1
     x1033 c_e_x2545_ -1
     x1033 c_u_x2651_ -1
     x1033 c_u_x3819_ 1
     x1033 c_u_x3854_ 1
     x1033 c_u_x3858_ 1
     x1033 c_u_x3859_ 1
     x1033 c_u_x3860_ 1
     x1033 c_u_x3861_ 1
     x1033 c_u_x3862_ 1
     x1033 c_u_x3863_ 1
     x1033 c_u_x3864_ 1
     x1033 c_u_x3865_ 1
     x1033 c_u_x3866_ 1
     x1033 c_u_x3867_ 1
     x1033 c_u_x3868_ 1
     x1034 c_e_x2545_ -1
     x1034 c_u_x2652_ -1
     x1034 c_u_x3820_ 1
     x1034 c_u_x3849_ 1
     x1034 c_u_x3854_ 1
     x1034 c_u_x3855_ 1
     x1034 c_u_x3859_ 1
     x1034 c_u_x3860_ 1
     x1034 c_u_x3861_ 1
     x1034 c_u_x3862_ 1
     x1034 c_u_x3863_ 1
     x1034 c_u_x3864_ 1
     x1034 c_u_x3865_ 1
     x1034 c_u_x3866_ 1
     x1034 c_u_x3867_ 1
     x1034 c_u_x3868_ 1
     x1035 c_e_x2545_ -1
     x1035 c_u_x2653_ -1
     x1035 c_u_x3821_ 1
     x1035 c_u_x3846_ 1
     x1035 c_u_x3849_ 1
     x1035 c_u_x3850_ 1
     x1035 c_u_x3854_ 1
     x1035 c_u_x3855_ 1
     x1035 c_u_x3856_ 1
     x1035 c_u_x3859_ 1
     x1035 c_u_x3860_ 1
     x1035 c_u_x3861_ 1
     x1035 c_u_x3862_ 1
     x1035 c_u_x3863_ 1
     x1035 c_u_x3864_ 1
     x1035 c_u_x3865_ 1
     x1035 c_u_x3866_ 1
     x1035 c_u_x3867_ 1
     x1035 c_u_x3868_ 1
     x1035 c_u_x3897_ 1
     x1035 c_u_x3898_ 1
     x1035 c_u_x3899_ 1
     x1036 c_e_x2545_ -1
     x1036 c_u_x2660_ -1
     x1036 c_u_x3822_ 1
     x1036 c_u_x3853_ 1
     x1036 c_u_x3858_ 1
     x1036 c_u_x3862_ 1
     x1036 c_u_x3863_ 1
     x1036 c_u_x3864_ 1
     x1036 c_u_x3865_ 1
     x1036 c_u_x3866_ 1
     x1036 c_u_x3867_ 1
     x1036 c_u_x3868_ 1
     x1037 c_e_x2545_ -1
     x1037 c_u_x2662_ -1
     x1037 c_u_x3823_ 1
     x1037 c_u_x3859_ 1
     x1037 c_u_x3863_ 1
     x1037 c_u_x3864_ 1
     x1037 c_u_x3865_ 1
     x1037 c_u_x3866_ 1
     x1037 c_u_x3867_ 1
     x1037 c_u_x3868_ 1
     x1038 c_e_x2545_ -1
     x1038 c_u_x2664_ -1
     x1038 c_u_x3824_ 1
     x1038 c_u_x3849_ 1
     x1038 c_u_x3854_ 1
     x1038 c_u_x3859_ 1
     x1038 c_u_x3860_ 1
     x1038 c_u_x3864_ 1
     x1038 c_u_x3865_ 1
     x1038 c_u_x3866_ 1
     x1038 c_u_x3867_ 1
     x1038 c_u_x3868_ 1
     x1039 c_e_x2545_ -1
     x1039 c_u_x2666_ -1
     x1039 c_u_x3825_ 1
     x1039 c_u_x3846_ 1
     x1039 c_u_x3849_ 1
     x1039 c_u_x3850_ 1
     x1039 c_u_x3854_ 1
     x1039 c_u_x3855_ 1
     x1039 c_u_x3859_ 1
     x1039 c_u_x3860_ 1
     x1039 c_u_x3861_ 1
     x1039 c_u_x3864_ 1
     x1039 c_u_x3865_ 1
     x1039 c_u_x3866_ 1
     x1039 c_u_x3867_ 1
     x1039 c_u_x3868_ 1
     x1040 c_e_x2545_ -1
     x1040 c_u_x2668_ -1
     x1040 c_u_x3826_ 1
     x1040 c_u_x3846_ 1
     x1040 c_u_x3847_ 1
     x1040 c_u_x3849_ 1
     x1040 c_u_x3850_ 1
     x1040 c_u_x3851_ 1
     x1040 c_u_x3854_ 1
     x1040 c_u_x3855_ 1
     x1040 c_u_x3856_ 1
     x1040 c_u_x3859_ 1
     x1040 c_u_x3860_ 1
     x1040 c_u_x3861_ 1
     x1040 c_u_x3862_ 1
     x1040 c_u_x3864_ 1
     x1040 c_u_x3865_ 1
     x1040 c_u_x3866_ 1
     x1040 c_u_x3867_ 1
     x1040 c_u_x3868_ 1
     x1040 c_u_x3896_ 1
     x1040 c_u_x3897_ 1
     x1040 c_u_x3898_ 1
     x1040 c_u_x3899_ 1
     x1041 c_e_x2545_ -1
     x1041 c_u_x2676_ -1
     x1041 c_u_x3827_ 1
     x1041 c_u_x3842_ 1
     x1041 c_u_x3847_ 1
     x1041 c_u_x3848_ 1
     x1041 c_u_x3852_ 1
     x1041 c_u_x3853_ 1
     x1041 c_u_x3857_ 1
     x1041 c_u_x3858_ 1
     x1041 c_u_x3862_ 1
     x1041 c_u_x3863_ 1
     x1041 c_u_x3866_ 1
     x1041 c_u_x3867_ 1
     x1041 c_u_x3868_ 1
     x1042 c_e_x2545_ -1
     x1042 c_u_x2678_ -1
     x1042 c_u_x3828_ 1
     x1042 c_u_x3848_ 1
     x1042 c_u_x3853_ 1
     x1042 c_u_x3858_ 1
     x1042 c_u_x3863_ 1
     x1042 c_u_x3867_ 1
     x1042 c_u_x3868_ 1
     x1043 c_e_x2545_ -1
     x1043 c_u_x2680_ -1
     x1043 c_u_x3829_ 1
     x1043 c_u_x3864_ 1
     x1043 c_u_x3868_ 1
     x1044 c_e_x2545_ -1
     x1044 c_u_x2682_ -1
     x1044 c_u_x2774_ -1
     x1044 c_u_x3830_ 1
     x1044 c_u_x3846_ 1
     x1044 c_u_x3849_ 1
     x1044 c_u_x3854_ 1
     x1044 c_u_x3859_ 1
     x1044 c_u_x3864_ 1
     x1044 c_u_x3865_ 1
     x1045 c_e_x2545_ -1
     x1045 c_u_x2684_ -1
     x1045 c_u_x3831_ 1
     x1045 c_u_x3846_ 1
     x1045 c_u_x3847_ 1
     x1045 c_u_x3849_ 1
     x1045 c_u_x3850_ 1
     x1045 c_u_x3854_ 1
     x1045 c_u_x3855_ 1
     x1045 c_u_x3859_ 1
     x1045 c_u_x3860_ 1
     x1045 c_u_x3864_ 1
     x1045 c_u_x3865_ 1
     x1045 c_u_x3866_ 1
     x1046 c_e_x2545_ -1
     x1046 c_u_x2686_ -1
     x1046 c_u_x2752_ -1
     x1046 c_u_x3832_ 1
     x1046 c_u_x3846_ 1
     x1046 c_u_x3847_ 1
     x1046 c_u_x3848_ 1
     x1046 c_u_x3849_ 1
     x1046 c_u_x3850_ 1
     x1046 c_u_x3851_ 1
     x1046 c_u_x3854_ 1
     x1046 c_u_x3855_ 1
     x1046 c_u_x3856_ 1
     x1046 c_u_x3859_ 1
     x1046 c_u_x3860_ 1
     x1046 c_u_x3861_ 1
     x1046 c_u_x3864_ 1
     x1046 c_u_x3865_ 1
     x1046 c_u_x3866_ 1
     x1046 c_u_x3867_ 1
     x1046 c_u_x3896_ 1
     x1046 c_u_x3897_ 1
     x1047 c_e_x2545_ -1
     x1047 c_u_x2698_ -1
     x1047 c_u_x2772_ -1
     x1047 c_u_x3833_ 1
     x1047 c_u_x3843_ 1
     x1047 c_u_x3846_ 1
     x1047 c_u_x3847_ 1
     x1047 c_u_x3848_ 1
     x1047 c_u_x3852_ 1
     x1047 c_u_x3853_ 1
     x1047 c_u_x3858_ 1
     x1047 c_u_x3863_ 1
     x1047 c_u_x3868_ 1
     x1048 c_e_x2545_ -1
     x1048 c_u_x2700_ -1
     x1048 c_u_x3834_ 1
     x1048 c_u_x3846_ 1
     x1048 c_u_x3847_ 1
     x1048 c_u_x3848_ 1
     x1048 c_u_x3849_ 1
     x1048 c_u_x3853_ 1
     x1049 c_e_x2545_ -1
     x1049 c_u_x2702_ -1
     x1049 c_u_x2774_ -1
     x1049 c_u_x3835_ 1
     x1049 c_u_x3846_ 1
     x1049 c_u_x3847_ 1
     x1049 c_u_x3848_ 1
     x1049 c_u_x3849_ 1
     x1049 c_u_x3850_ 1
     x1049 c_u_x3854_ 1
     x1049 c_u_x3859_ 1
     x1049 c_u_x3864_ 1
     x1050 c_e_x2545_ -1
     x1050 c_u_x2704_ -1
     x1050 c_u_x2740_ -1
     x1050 c_u_x3836_ 1
     x1050 c_u_x3846_ 1
     x1050 c_u_x3847_ 1
     x1050 c_u_x3848_ 1
     x1050 c_u_x3849_ 1
     x1050 c_u_x3850_ 1
     x1050 c_u_x3851_ 1
     x1050 c_u_x3854_ 1
     x1050 c_u_x3855_ 1
     x1050 c_u_x3859_ 1
     x1050 c_u_x3860_ 1
     x1050 c_u_x3864_ 1
     x1050 c_u_x3865_ 1
     x1051 c_e_x2545_ -1
     x1051 c_u_x2706_ -1
     x1051 c_u_x2746_ -1
     x1051 c_u_x2752_ -1
     x1051 c_u_x3837_ 1
     x1051 c_u_x3846_ 1
     x1051 c_u_x3847_ 1
     x1051 c_u_x3848_ 1
     x1051 c_u_x3849_ 1
     x1051 c_u_x3850_ 1
     x1051 c_u_x3851_ 1
     x1051 c_u_x3852_ 1
     x1051 c_u_x3854_ 1
     x1051 c_u_x3855_ 1
     x1051 c_u_x3856_ 1
     x1051 c_u_x3859_ 1
     x1051 c_u_x3860_ 1
     x1051 c_u_x3861_ 1
     x1051 c_u_x3864_ 1
     x1051 c_u_x3865_ 1
     x1051 c_u_x3866_ 1
     x1051 c_u_x3896_ 1
     x1051 c_u_x3897_ 1
     x1052 c_e_x2545_ -1
     x1052 c_u_x2716_ -1
     x1052 c_u_x2754_ -1
     x1052 c_u_x2758_ -1
     x1052 c_u_x3838_ 1
     x1052 c_u_x3844_ 1
     x1052 c_u_x3846_ 1
     x1052 c_u_x3847_ 1
     x1052 c_u_x3848_ 1
     x1052 c_u_x3849_ 1
     x1052 c_u_x3850_ 1
     x1052 c_u_x3851_ 1
     x1052 c_u_x3852_ 1
     x1052 c_u_x3853_ 1
     x1052 c_u_x3857_ 1
     x1052 c_u_x3858_ 1
     x1052 c_u_x3863_ 1
     x1052 c_u_x3868_ 1
     x1053 c_e_x2545_ -1
     x1053 c_u_x2718_ -1
     x1053 c_u_x2758_ -1
     x1053 c_u_x3839_ 1
     x1053 c_u_x3845_ 1
     x1053 c_u_x3846_ 1
     x1053 c_u_x3847_ 1
     x1053 c_u_x3848_ 1
     x1053 c_u_x3849_ 1
     x1053 c_u_x3850_ 1
     x1053 c_u_x3851_ 1
     x1053 c_u_x3852_ 1
     x1053 c_u_x3853_ 1
     x1053 c_u_x3854_ 1
     x1053 c_u_x3858_ 1
     x1054 c_e_x2545_ -1
     x1054 c_u_x2720_ -1
     x1054 c_u_x2738_ -1
     x1054 c_u_x3840_ 1
     x1054 c_u_x3846_ 1
     x1054 c_u_x3847_ 1
     x1054 c_u_x3848_ 1
     x1054 c_u_x3849_ 1
     x1054 c_u_x3850_ 1
     x1054 c_u_x3851_ 1
     x1054 c_u_x3852_ 1
     x1054 c_u_x3853_ 1
     x1054 c_u_x3854_ 1
     x1054 c_u_x3855_ 1
     x1054 c_u_x3859_ 1
     x1054 c_u_x3864_ 1
     x1055 c_e_x2545_ -1
     x1055 c_u_x2722_ -1
     x1055 c_u_x2740_ -1
     x1055 c_u_x2748_ -1
     x1055 c_u_x2765_ -1
     x1055 c_u_x3841_ 1
     x1055 c_u_x3846_ 1
     x1055 c_u_x3847_ 1
     x1055 c_u_x3848_ 1
     x1055 c_u_x3849_ 1
     x1055 c_u_x3850_ 1
     x1055 c_u_x3851_ 1
     x1055 c_u_x3852_ 1
     x1055 c_u_x3853_ 1
     x1055 c_u_x3854_ 1
     x1055 c_u_x3855_ 1
     x1055 c_u_x3856_ 1
     x1055 c_u_x3859_ 1
     x1055 c_u_x3860_ 1
     x1055 c_u_x3864_ 1
     x1055 c_u_x3865_ 1
     x1056 c_e_x2547_ -1
     x1056 c_u_x2650_ -1
     x1056 c_u_x3846_ 1
     x1056 c_u_x3878_ 1
     x1056 c_u_x3882_ 1
     x1056 c_u_x3883_ 1
     x1056 c_u_x3884_ 1
     x1056 c_u_x3885_ 1
     x1056 c_u_x3886_ 1
     x1056 c_u_x3887_ 1
     x1056 c_u_x3888_ 1
     x1056 c_u_x3889_ 1
     x1056 c_u_x3890_ 1
     x1056 c_u_x3891_ 1
     x1056 c_u_x3892_ 1
     x1056 c_u_x3893_ 1
     x1056 c_u_x3894_ 1
     x1056 c_u_x3895_ 1
     x1057 c_e_x2547_ -1
     x1057 c_u_x2651_ -1
     x1057 c_u_x3847_ 1
     x1057 c_u_x3878_ 1
     x1057 c_u_x3879_ 1
     x1057 c_u_x3883_ 1
     x1057 c_u_x3884_ 1
     x1057 c_u_x3885_ 1
     x1057 c_u_x3886_ 1
     x1057 c_u_x3887_ 1
     x1057 c_u_x3888_ 1
     x1057 c_u_x3889_ 1
     x1057 c_u_x3890_ 1
     x1057 c_u_x3891_ 1
     x1057 c_u_x3892_ 1
     x1057 c_u_x3893_ 1
     x1057 c_u_x3894_ 1
     x1057 c_u_x3895_ 1
     x1058 c_e_x2547_ -1
     x1058 c_u_x2652_ -1
     x1058 c_u_x3848_ 1
     x1058 c_u_x3874_ 1
     x1058 c_u_x3878_ 1
     x1058 c_u_x3879_ 1
     x1058 c_u_x3880_ 1
     x1058 c_u_x3884_ 1
     x1058 c_u_x3885_ 1
     x1058 c_u_x3886_ 1
     x1058 c_u_x3887_ 1
     x1058 c_u_x3888_ 1
     x1058 c_u_x3889_ 1
     x1058 c_u_x3890_ 1
     x1058 c_u_x3891_ 1
     x1058 c_u_x3892_ 1
     x1058 c_u_x3893_ 1
     x1058 c_u_x3894_ 1
     x1058 c_u_x3895_ 1
     x1058 c_u_x3923_ 1
     x1058 c_u_x3924_ 1
     x1059 c_e_x2547_ -1
     x1059 c_u_x2658_ -1
     x1059 c_u_x3849_ 1
     x1059 c_u_x3877_ 1
     x1059 c_u_x3882_ 1
     x1059 c_u_x3883_ 1
     x1059 c_u_x3887_ 1
     x1059 c_u_x3888_ 1
     x1059 c_u_x3889_ 1
     x1059 c_u_x3890_ 1
     x1059 c_u_x3891_ 1
     x1059 c_u_x3892_ 1
     x1059 c_u_x3893_ 1
     x1059 c_u_x3894_ 1
     x1059 c_u_x3895_ 1
     x1060 c_e_x2547_ -1
     x1060 c_u_x2660_ -1
     x1060 c_u_x3850_ 1
     x1060 c_u_x3883_ 1
     x1060 c_u_x3884_ 1
     x1060 c_u_x3888_ 1
     x1060 c_u_x3889_ 1
     x1060 c_u_x3890_ 1
     x1060 c_u_x3891_ 1
     x1060 c_u_x3892_ 1
     x1060 c_u_x3893_ 1
     x1060 c_u_x3894_ 1
     x1060 c_u_x3895_ 1
     x1061 c_e_x2547_ -1
     x1061 c_u_x2662_ -1
     x1061 c_u_x3851_ 1
     x1061 c_u_x3878_ 1
     x1061 c_u_x3884_ 1
     x1061 c_u_x3885_ 1
     x1061 c_u_x3889_ 1
     x1061 c_u_x3890_ 1
     x1061 c_u_x3891_ 1
     x1061 c_u_x3892_ 1
     x1061 c_u_x3893_ 1
     x1061 c_u_x3894_ 1
     x1061 c_u_x3895_ 1
     x1062 c_e_x2547_ -1
     x1062 c_u_x2664_ -1
     x1062 c_u_x3852_ 1
     x1062 c_u_x3874_ 1
     x1062 c_u_x3878_ 1
     x1062 c_u_x3879_ 1
     x1062 c_u_x3884_ 1
     x1062 c_u_x3885_ 1
     x1062 c_u_x3886_ 1
     x1062 c_u_x3890_ 1
     x1062 c_u_x3891_ 1
     x1062 c_u_x3892_ 1
     x1062 c_u_x3893_ 1
     x1062 c_u_x3894_ 1
     x1062 c_u_x3895_ 1
     x1063 c_e_x2547_ -1
     x1063 c_u_x2666_ -1
     x1063 c_u_x3853_ 1
     x1063 c_u_x3872_ 1
     x1063 c_u_x3874_ 1
     x1063 c_u_x3875_ 1
     x1063 c_u_x3878_ 1
     x1063 c_u_x3879_ 1
     x1063 c_u_x3880_ 1
     x1063 c_u_x3884_ 1
     x1063 c_u_x3885_ 1
     x1063 c_u_x3886_ 1
     x1063 c_u_x3887_ 1
     x1063 c_u_x3890_ 1
     x1063 c_u_x3891_ 1
     x1063 c_u_x3892_ 1
     x1063 c_u_x3893_ 1
     x1063 c_u_x3894_ 1
     x1063 c_u_x3895_ 1
     x1063 c_u_x3923_ 1
     x1063 c_u_x3924_ 1
     x1064 c_e_x2547_ -1
     x1064 c_u_x2676_ -1
     x1064 c_u_x3854_ 1
     x1064 c_u_x3873_ 1
     x1064 c_u_x3877_ 1
     x1064 c_u_x3882_ 1
     x1064 c_u_x3883_ 1
     x1064 c_u_x3888_ 1
     x1064 c_u_x3889_ 1
     x1064 c_u_x3892_ 1
     x1064 c_u_x3893_ 1
     x1064 c_u_x3894_ 1
     x1064 c_u_x3895_ 1
     x1065 c_e_x2547_ -1
     x1065 c_u_x2678_ -1
     x1065 c_u_x3855_ 1
     x1065 c_u_x3883_ 1
     x1065 c_u_x3889_ 1
     x1065 c_u_x3893_ 1
     x1065 c_u_x3894_ 1
     x1065 c_u_x3895_ 1
     x1066 c_e_x2547_ -1
     x1066 c_u_x2680_ -1
     x1066 c_u_x3856_ 1
     x1066 c_u_x3878_ 1
     x1066 c_u_x3884_ 1
     x1066 c_u_x3890_ 1
     x1066 c_u_x3894_ 1
     x1066 c_u_x3895_ 1
     x1067 c_e_x2547_ -1
     x1067 c_u_x2682_ -1
     x1067 c_u_x2774_ -1
     x1067 c_u_x3857_ 1
     x1067 c_u_x3872_ 1
     x1067 c_u_x3874_ 1
     x1067 c_u_x3878_ 1
     x1067 c_u_x3879_ 1
     x1067 c_u_x3884_ 1
     x1067 c_u_x3885_ 1
     x1067 c_u_x3890_ 1
     x1067 c_u_x3891_ 1
     x1067 c_u_x3894_ 1
     x1067 c_u_x3895_ 1
     x1068 c_e_x2547_ -1
     x1068 c_u_x2684_ -1
     x1068 c_u_x3858_ 1
     x1068 c_u_x3872_ 1
     x1068 c_u_x3873_ 1
     x1068 c_u_x3874_ 1
     x1068 c_u_x3875_ 1
     x1068 c_u_x3878_ 1
     x1068 c_u_x3879_ 1
     x1068 c_u_x3880_ 1
     x1068 c_u_x3884_ 1
     x1068 c_u_x3885_ 1
     x1068 c_u_x3886_ 1
     x1068 c_u_x3890_ 1
     x1068 c_u_x3891_ 1
     x1068 c_u_x3892_ 1
     x1068 c_u_x3894_ 1
     x1068 c_u_x3895_ 1
     x1069 c_e_x2547_ -1
     x1069 c_u_x2696_ -1
     x1069 c_u_x2772_ -1
     x1069 c_u_x3859_ 1
     x1069 c_u_x3869_ 1
     x1069 c_u_x3872_ 1
     x1069 c_u_x3873_ 1
     x1069 c_u_x3876_ 1
     x1069 c_u_x3877_ 1
     x1069 c_u_x3882_ 1
     x1069 c_u_x3883_ 1
     x1069 c_u_x3888_ 1
     x1069 c_u_x3889_ 1
     x1069 c_u_x3893_ 1
     x1069 c_u_x3895_ 1
     x1070 c_e_x2547_ -1
     x1070 c_u_x2698_ -1
     x1070 c_u_x2772_ -1
     x1070 c_u_x3860_ 1
     x1070 c_u_x3872_ 1
     x1070 c_u_x3873_ 1
     x1070 c_u_x3877_ 1
     x1070 c_u_x3883_ 1
     x1070 c_u_x3889_ 1
     x1071 c_e_x2547_ -1
     x1071 c_u_x2700_ -1
     x1071 c_u_x3861_ 1
     x1071 c_u_x3872_ 1
     x1071 c_u_x3873_ 1
     x1071 c_u_x3874_ 1
     x1071 c_u_x3878_ 1
     x1071 c_u_x3884_ 1
     x1072 c_e_x2547_ -1
     x1072 c_u_x2702_ -1
     x1072 c_u_x2774_ -1
     x1072 c_u_x3862_ 1
     x1072 c_u_x3872_ 1
     x1072 c_u_x3873_ 1
     x1072 c_u_x3874_ 1
     x1072 c_u_x3875_ 1
     x1072 c_u_x3878_ 1
     x1072 c_u_x3879_ 1
     x1072 c_u_x3884_ 1
     x1072 c_u_x3885_ 1
     x1072 c_u_x3890_ 1
     x1072 c_u_x3894_ 1
     x1073 c_e_x2547_ -1
     x1073 c_u_x2704_ -1
     x1073 c_u_x2740_ -1
     x1073 c_u_x3863_ 1
     x1073 c_u_x3872_ 1
     x1073 c_u_x3873_ 1
     x1073 c_u_x3874_ 1
     x1073 c_u_x3875_ 1
     x1073 c_u_x3876_ 1
     x1073 c_u_x3878_ 1
     x1073 c_u_x3879_ 1
     x1073 c_u_x3880_ 1
     x1073 c_u_x3884_ 1
     x1073 c_u_x3885_ 1
     x1073 c_u_x3886_ 1
     x1073 c_u_x3890_ 1
     x1073 c_u_x3891_ 1
     x1073 c_u_x3894_ 1
     x1073 c_u_x3895_ 1
     x1074 c_e_x2547_ -1
     x1074 c_u_x2714_ -1
     x1074 c_u_x3864_ 1
     x1074 c_u_x3870_ 1
     x1074 c_u_x3872_ 1
     x1074 c_u_x3873_ 1
     x1074 c_u_x3874_ 1
     x1074 c_u_x3875_ 1
     x1074 c_u_x3876_ 1
     x1074 c_u_x3877_ 1
     x1074 c_u_x3881_ 1
     x1074 c_u_x3882_ 1
     x1074 c_u_x3883_ 1
     x1074 c_u_x3888_ 1
     x1074 c_u_x3889_ 1
     x1074 c_u_x3893_ 1
     x1075 c_e_x2547_ -1
     x1075 c_u_x2716_ -1
     x1075 c_u_x2754_ -1
     x1075 c_u_x2758_ -1
     x1075 c_u_x3865_ 1
     x1075 c_u_x3871_ 1
     x1075 c_u_x3872_ 1
     x1075 c_u_x3873_ 1
     x1075 c_u_x3874_ 1
     x1075 c_u_x3875_ 1
     x1075 c_u_x3876_ 1
     x1075 c_u_x3877_ 1
     x1075 c_u_x3878_ 1
     x1075 c_u_x3882_ 1
     x1075 c_u_x3883_ 1
     x1075 c_u_x3889_ 1
     x1076 c_e_x2547_ -1
     x1076 c_u_x2718_ -1
     x1076 c_u_x2758_ -1
     x1076 c_u_x3866_ 1
     x1076 c_u_x3872_ 1
     x1076 c_u_x3873_ 1
     x1076 c_u_x3874_ 1
     x1076 c_u_x3875_ 1
     x1076 c_u_x3876_ 1
     x1076 c_u_x3877_ 1
     x1076 c_u_x3878_ 1
     x1076 c_u_x3879_ 1
     x1076 c_u_x3883_ 1
     x1076 c_u_x3884_ 1
     x1077 c_e_x2547_ -1
     x1077 c_u_x2720_ -1
     x1077 c_u_x2738_ -1
     x1077 c_u_x3867_ 1
     x1077 c_u_x3872_ 1
     x1077 c_u_x3873_ 1
     x1077 c_u_x3874_ 1
     x1077 c_u_x3875_ 1
     x1077 c_u_x3876_ 1
     x1077 c_u_x3877_ 1
     x1077 c_u_x3878_ 1
     x1077 c_u_x3879_ 1
     x1077 c_u_x3880_ 1
     x1077 c_u_x3884_ 1
     x1077 c_u_x3885_ 1
     x1077 c_u_x3890_ 1
     x1078 c_e_x2547_ -1
     x1078 c_u_x2722_ -1
     x1078 c_u_x2740_ -1
     x1078 c_u_x2748_ -1
     x1078 c_u_x3868_ 1
     x1078 c_u_x3872_ 1
     x1078 c_u_x3873_ 1
     x1078 c_u_x3874_ 1
     x1078 c_u_x3875_ 1
     x1078 c_u_x3876_ 1
     x1078 c_u_x3877_ 1
     x1078 c_u_x3878_ 1
     x1078 c_u_x3879_ 1
     x1078 c_u_x3880_ 1
     x1078 c_u_x3881_ 1
     x1078 c_u_x3884_ 1
     x1078 c_u_x3885_ 1
     x1078 c_u_x3886_ 1
     x1078 c_u_x3890_ 1
     x1078 c_u_x3891_ 1
     x1078 c_u_x3894_ 1
     x1078 c_u_x3922_ 1
     x1079 c_e_x2549_ -1
     x1079 c_u_x2650_ -1
     x1079 c_u_x3872_ 1
     x1079 c_u_x3904_ 1
     x1079 c_u_x3908_ 1
     x1079 c_u_x3909_ 1
     x1079 c_u_x3910_ 1
     x1079 c_u_x3911_ 1
     x1079 c_u_x3912_ 1
     x1079 c_u_x3913_ 1
     x1079 c_u_x3914_ 1
     x1079 c_u_x3915_ 1
     x1079 c_u_x3916_ 1
     x1079 c_u_x3917_ 1
     x1079 c_u_x3918_ 1
     x1079 c_u_x3919_ 1
     x1079 c_u_x3920_ 1
     x1079 c_u_x3921_ 1
     x1080 c_e_x2549_ -1
     x1080 c_u_x2651_ -1
     x1080 c_u_x3873_ 1
     x1080 c_u_x3900_ 1
     x1080 c_u_x3904_ 1
     x1080 c_u_x3905_ 1
     x1080 c_u_x3909_ 1
     x1080 c_u_x3910_ 1
     x1080 c_u_x3911_ 1
     x1080 c_u_x3912_ 1
     x1080 c_u_x3913_ 1
     x1080 c_u_x3914_ 1
     x1080 c_u_x3915_ 1
     x1080 c_u_x3916_ 1
     x1080 c_u_x3917_ 1
     x1080 c_u_x3918_ 1
     x1080 c_u_x3919_ 1
     x1080 c_u_x3920_ 1
     x1080 c_u_x3921_ 1
     x1081 c_e_x2549_ -1
     x1081 c_u_x2658_ -1
     x1081 c_u_x3874_ 1
     x1081 c_u_x3908_ 1
     x1081 c_u_x3912_ 1
     x1081 c_u_x3913_ 1
     x1081 c_u_x3914_ 1
     x1081 c_u_x3915_ 1
     x1081 c_u_x3916_ 1
     x1081 c_u_x3917_ 1
     x1081 c_u_x3918_ 1
     x1081 c_u_x3919_ 1
     x1081 c_u_x3920_ 1
     x1081 c_u_x3921_ 1
     x1082 c_e_x2549_ -1
     x1082 c_u_x2660_ -1
     x1082 c_u_x3875_ 1
     x1082 c_u_x3909_ 1
     x1082 c_u_x3913_ 1
     x1082 c_u_x3914_ 1
     x1082 c_u_x3915_ 1
     x1082 c_u_x3916_ 1
     x1082 c_u_x3917_ 1
     x1082 c_u_x3918_ 1
     x1082 c_u_x3919_ 1
     x1082 c_u_x3920_ 1
     x1082 c_u_x3921_ 1
     x1083 c_e_x2549_ -1
     x1083 c_u_x2662_ -1
     x1083 c_u_x3876_ 1
     x1083 c_u_x3900_ 1
     x1083 c_u_x3904_ 1
     x1083 c_u_x3909_ 1
     x1083 c_u_x3910_ 1
     x1083 c_u_x3914_ 1
     x1083 c_u_x3915_ 1
     x1083 c_u_x3916_ 1
     x1083 c_u_x3917_ 1
     x1083 c_u_x3918_ 1
     x1083 c_u_x3919_ 1
     x1083 c_u_x3920_ 1
     x1083 c_u_x3921_ 1
     x1084 c_e_x2549_ -1
     x1084 c_u_x2664_ -1
     x1084 c_u_x3877_ 1
     x1084 c_u_x3900_ 1
     x1084 c_u_x3901_ 1
     x1084 c_u_x3904_ 1
     x1084 c_u_x3905_ 1
     x1084 c_u_x3909_ 1
     x1084 c_u_x3910_ 1
     x1084 c_u_x3911_ 1
     x1084 c_u_x3914_ 1
     x1084 c_u_x3915_ 1
     x1084 c_u_x3916_ 1
     x1084 c_u_x3917_ 1
     x1084 c_u_x3918_ 1
     x1084 c_u_x3919_ 1
     x1084 c_u_x3920_ 1
     x1084 c_u_x3921_ 1
     x1085 c_e_x2549_ -1
     x1085 c_u_x2674_ -1
     x1085 c_u_x3878_ 1
     x1085 c_u_x3896_ 1
     x1085 c_u_x3903_ 1
     x1085 c_u_x3907_ 1
     x1085 c_u_x3908_ 1
     x1085 c_u_x3912_ 1
     x1085 c_u_x3913_ 1
     x1085 c_u_x3916_ 1
     x1085 c_u_x3917_ 1
     x1085 c_u_x3918_ 1
     x1085 c_u_x3919_ 1
     x1085 c_u_x3920_ 1
     x1085 c_u_x3921_ 1
     x1086 c_e_x2549_ -1
     x1086 c_u_x2676_ -1
     x1086 c_u_x3879_ 1
     x1086 c_u_x3908_ 1
     x1086 c_u_x3913_ 1
     x1086 c_u_x3917_ 1
     x1086 c_u_x3918_ 1
     x1086 c_u_x3919_ 1
     x1086 c_u_x3920_ 1
     x1086 c_u_x3921_ 1
     x1087 c_e_x2549_ -1
     x1087 c_u_x2678_ -1
     x1087 c_u_x3880_ 1
     x1087 c_u_x3914_ 1
     x1087 c_u_x3918_ 1
     x1087 c_u_x3919_ 1
     x1087 c_u_x3920_ 1
     x1087 c_u_x3921_ 1
     x1088 c_e_x2549_ -1
     x1088 c_u_x2680_ -1
     x1088 c_u_x3881_ 1
     x1088 c_u_x3900_ 1
     x1088 c_u_x3904_ 1
     x1088 c_u_x3909_ 1
     x1088 c_u_x3914_ 1
     x1088 c_u_x3915_ 1
     x1088 c_u_x3919_ 1
     x1088 c_u_x3920_ 1
     x1088 c_u_x3921_ 1
     x1089 c_e_x2549_ -1
     x1089 c_u_x2682_ -1
     x1089 c_u_x2774_ -1
     x1089 c_u_x3882_ 1
     x1089 c_u_x3900_ 1
     x1089 c_u_x3901_ 1
     x1089 c_u_x3904_ 1
     x1089 c_u_x3905_ 1
     x1089 c_u_x3909_ 1
     x1089 c_u_x3910_ 1
     x1089 c_u_x3914_ 1
     x1089 c_u_x3915_ 1
     x1089 c_u_x3916_ 1
     x1089 c_u_x3919_ 1
     x1089 c_u_x3920_ 1
     x1089 c_u_x3921_ 1
     x1090 c_e_x2549_ -1
     x1090 c_u_x2684_ -1
     x1090 c_u_x3883_ 1
     x1090 c_u_x3900_ 1
     x1090 c_u_x3901_ 1
     x1090 c_u_x3902_ 1
     x1090 c_u_x3904_ 1
     x1090 c_u_x3905_ 1
     x1090 c_u_x3906_ 1
     x1090 c_u_x3909_ 1
     x1090 c_u_x3910_ 1
     x1090 c_u_x3911_ 1
     x1090 c_u_x3914_ 1
     x1090 c_u_x3915_ 1
     x1090 c_u_x3916_ 1
     x1090 c_u_x3917_ 1
     x1090 c_u_x3919_ 1
     x1090 c_u_x3920_ 1
     x1090 c_u_x3921_ 1
     x1091 c_e_x2549_ -1
     x1091 c_u_x2694_ -1
     x1091 c_u_x3884_ 1
     x1091 c_u_x3897_ 1
     x1091 c_u_x3902_ 1
     x1091 c_u_x3903_ 1
     x1091 c_u_x3907_ 1
     x1091 c_u_x3908_ 1
     x1091 c_u_x3912_ 1
     x1091 c_u_x3913_ 1
     x1091 c_u_x3917_ 1
     x1091 c_u_x3918_ 1
     x1091 c_u_x3920_ 1
     x1091 c_u_x3921_ 1
     x1092 c_e_x2549_ -1
     x1092 c_u_x2696_ -1
     x1092 c_u_x2772_ -1
     x1092 c_u_x3885_ 1
     x1092 c_u_x3903_ 1
     x1092 c_u_x3908_ 1
     x1092 c_u_x3913_ 1
     x1092 c_u_x3918_ 1
     x1092 c_u_x3921_ 1
     x1093 c_e_x2549_ -1
     x1093 c_u_x2698_ -1
     x1093 c_u_x2772_ -1
     x1093 c_u_x3886_ 1
     x1093 c_u_x3900_ 1
     x1094 c_e_x2549_ -1
     x1094 c_u_x2700_ -1
     x1094 c_u_x3887_ 1
     x1094 c_u_x3900_ 1
     x1094 c_u_x3901_ 1
     x1094 c_u_x3904_ 1
     x1094 c_u_x3909_ 1
     x1094 c_u_x3914_ 1
     x1094 c_u_x3919_ 1
     x1095 c_e_x2549_ -1
     x1095 c_u_x2702_ -1
     x1095 c_u_x2774_ -1
     x1095 c_u_x3888_ 1
     x1095 c_u_x3900_ 1
     x1095 c_u_x3901_ 1
     x1095 c_u_x3902_ 1
     x1095 c_u_x3904_ 1
     x1095 c_u_x3905_ 1
     x1095 c_u_x3909_ 1
     x1095 c_u_x3910_ 1
     x1095 c_u_x3914_ 1
     x1095 c_u_x3915_ 1
     x1095 c_u_x3919_ 1
     x1095 c_u_x3920_ 1
     x1096 c_e_x2549_ -1
     x1096 c_u_x2704_ -1
     x1096 c_u_x2740_ -1
     x1096 c_u_x3889_ 1
     x1096 c_u_x3900_ 1
     x1096 c_u_x3901_ 1
     x1096 c_u_x3902_ 1
     x1096 c_u_x3903_ 1
     x1096 c_u_x3904_ 1
     x1096 c_u_x3905_ 1
     x1096 c_u_x3906_ 1
     x1096 c_u_x3909_ 1
     x1096 c_u_x3910_ 1
     x1096 c_u_x3911_ 1
     x1096 c_u_x3914_ 1
     x1096 c_u_x3915_ 1
     x1096 c_u_x3916_ 1
     x1096 c_u_x3919_ 1
     x1096 c_u_x3920_ 1
     x1096 c_u_x3921_ 1
     x1097 c_e_x2549_ -1
     x1097 c_u_x2714_ -1
     x1097 c_u_x3890_ 1
     x1097 c_u_x3898_ 1
     x1097 c_u_x3900_ 1
     x1097 c_u_x3901_ 1
     x1097 c_u_x3902_ 1
     x1097 c_u_x3903_ 1
     x1097 c_u_x3907_ 1
     x1097 c_u_x3908_ 1
     x1097 c_u_x3913_ 1
     x1097 c_u_x3918_ 1
     x1098 c_e_x2549_ -1
     x1098 c_u_x2716_ -1
     x1098 c_u_x2754_ -1
     x1098 c_u_x2758_ -1
     x1098 c_u_x3891_ 1
     x1098 c_u_x3900_ 1
     x1098 c_u_x3901_ 1
     x1098 c_u_x3902_ 1
     x1098 c_u_x3903_ 1
     x1098 c_u_x3904_ 1
     x1098 c_u_x3908_ 1
     x1099 c_e_x2549_ -1
     x1099 c_u_x2718_ -1
     x1099 c_u_x2758_ -1
     x1099 c_u_x3892_ 1
     x1099 c_u_x3900_ 1
     x1099 c_u_x3901_ 1
     x1099 c_u_x3902_ 1
     x1099 c_u_x3903_ 1
     x1099 c_u_x3904_ 1
     x1099 c_u_x3905_ 1
     x1099 c_u_x3909_ 1
     x1099 c_u_x3914_ 1
     x1100 c_e_x2549_ -1
     x1100 c_u_x2720_ -1
     x1100 c_u_x2738_ -1
     x1100 c_u_x3893_ 1
     x1100 c_u_x3900_ 1
     x1100 c_u_x3901_ 1
     x1100 c_u_x3902_ 1
     x1100 c_u_x3903_ 1
     x1100 c_u_x3904_ 1
     x1100 c_u_x3905_ 1
     x1100 c_u_x3906_ 1
     x1100 c_u_x3909_ 1
     x1100 c_u_x3910_ 1
     x1100 c_u_x3914_ 1
     x1100 c_u_x3915_ 1
     x1100 c_u_x3919_ 1
     x1101 c_e_x2549_ -1
     x1101 c_u_x2730_ -1
     x1101 c_u_x2754_ -1
     x1101 c_u_x3894_ 1
     x1101 c_u_x3899_ 1
     x1101 c_u_x3900_ 1
     x1101 c_u_x3901_ 1
     x1101 c_u_x3902_ 1
     x1101 c_u_x3903_ 1
     x1101 c_u_x3904_ 1
     x1101 c_u_x3905_ 1
     x1101 c_u_x3906_ 1
     x1101 c_u_x3907_ 1
     x1101 c_u_x3908_ 1
     x1101 c_u_x3909_ 1
     x1101 c_u_x3913_ 1
     x1102 c_e_x2549_ -1
     x1102 c_u_x2732_ -1
     x1102 c_u_x3895_ 1
     x1102 c_u_x3900_ 1
     x1102 c_u_x3901_ 1
     x1102 c_u_x3902_ 1
     x1102 c_u_x3903_ 1
     x1102 c_u_x3904_ 1
     x1102 c_u_x3905_ 1
     x1102 c_u_x3906_ 1
     x1102 c_u_x3907_ 1
     x1102 c_u_x3908_ 1
     x1102 c_u_x3909_ 1
     x1102 c_u_x3910_ 1
     x1102 c_u_x3914_ 1
     x1103 x2434 0.00075175534873930653
     x1103 c_e_x2551_ -1
     x1103 c_u_x3900_ 1
     x1103 c_u_x3922_ 1
     x1104 c_e_x2551_ -1
     x1104 c_u_x2658_ -1
     x1104 c_u_x3901_ 1
     x1105 c_e_x2551_ -1
     x1105 c_u_x2660_ -1
     x1105 c_u_x3902_ 1
     x1106 c_e_x2551_ -1
     x1106 c_u_x2662_ -1
     x1106 c_u_x3903_ 1
     x1107 c_e_x2551_ -1
     x1107 c_u_x2674_ -1
     x1107 c_u_x3904_ 1
     x1108 c_e_x2551_ -1
     x1108 c_u_x2676_ -1
     x1108 c_u_x3905_ 1
     x1109 c_e_x2551_ -1
     x1109 c_u_x2678_ -1
     x1109 c_u_x3906_ 1
     x1110 c_e_x2551_ -1
     x1110 c_u_x2680_ -1
     x1110 c_u_x3907_ 1
     x1111 c_e_x2551_ -1
     x1111 c_u_x2682_ -1
     x1111 c_u_x2774_ -1
     x1111 c_u_x3908_ 1
     x1112 c_e_x2551_ -1
     x1112 c_u_x2694_ -1
     x1112 c_u_x3909_ 1
     x1113 c_e_x2551_ -1
     x1113 c_u_x2696_ -1
     x1113 c_u_x2772_ -1
     x1113 c_u_x3910_ 1
     x1114 c_e_x2551_ -1
     x1114 c_u_x2698_ -1
     x1114 c_u_x2772_ -1
     x1114 c_u_x3911_ 1
     x1115 c_e_x2551_ -1
     x1115 c_u_x2700_ -1
     x1115 c_u_x3912_ 1
     x1116 c_e_x2551_ -1
     x1116 c_u_x2702_ -1
     x1116 c_u_x2774_ -1
     x1116 c_u_x3913_ 1
     x1117 x2434 0.00075175534873930653
     x1117 c_e_x2551_ -1
     x1117 c_u_x3914_ 1
     x1117 c_u_x3923_ 1
     x1118 c_e_x2551_ -1
     x1118 c_u_x2714_ -1
     x1118 c_u_x3915_ 1
     x1119 c_e_x2551_ -1
     x1119 c_u_x2716_ -1
     x1119 c_u_x2754_ -1
     x1119 c_u_x2758_ -1
     x1119 c_u_x3916_ 1
     x1120 c_e_x2551_ -1
     x1120 c_u_x2718_ -1
     x1120 c_u_x2758_ -1
     x1120 c_u_x3917_ 1
     x1121 c_e_x2551_ -1
     x1121 c_u_x2720_ -1
     x1121 c_u_x2738_ -1
     x1121 c_u_x3918_ 1
     x1122 x2434 0.00075175534873930653
     x1122 c_e_x2551_ -1
     x1122 c_u_x3919_ 1
     x1122 c_u_x3924_ 1
     x1123 c_e_x2551_ -1
     x1123 c_u_x2730_ -1
     x1123 c_u_x2754_ -1
     x1123 c_u_x3920_ 1
     x1124 c_e_x2551_ -1
     x1124 c_u_x2732_ -1
     x1124 c_u_x3921_ 1
     x1125 c_e_x2553_ -1
     x1125 c_u_x2636_ -1
     x1125 c_u_x2770_ -1
     x1125 c_u_x3925_ 1
     x1125 c_u_x3955_ 1
     x1125 c_u_x3959_ 1
     x1125 c_u_x3960_ 1
     x1125 c_u_x3961_ 1
     x1125 c_u_x3962_ 1
     x1125 c_u_x3963_ 1
     x1125 c_u_x3964_ 1
     x1125 c_u_x3965_ 1
     x1125 c_u_x3966_ 1
     x1125 c_u_x3967_ 1
     x1125 c_u_x3968_ 1
     x1125 c_u_x3969_ 1
     x1125 c_u_x3970_ 1
     x1125 c_u_x3971_ 1
     x1125 c_u_x3972_ 1
     x1125 c_u_x3973_ 1
     x1125 c_u_x3974_ 1
     x1125 c_u_x3975_ 1
     x1125 c_u_x4003_ 1
     x1125 c_u_x4004_ 1
     x1125 c_u_x4005_ 1
     x1126 c_e_x2553_ -1
     x1126 c_u_x2637_ -1
     x1126 c_u_x3926_ 1
     x1126 c_u_x3956_ 1
     x1126 c_u_x3960_ 1
     x1126 c_u_x3961_ 1
     x1126 c_u_x3962_ 1
     x1126 c_u_x3963_ 1
     x1126 c_u_x3964_ 1
     x1126 c_u_x3965_ 1
     x1126 c_u_x3966_ 1
     x1126 c_u_x3967_ 1
     x1126 c_u_x3968_ 1
     x1126 c_u_x3969_ 1
     x1126 c_u_x3970_ 1
     x1126 c_u_x3971_ 1
     x1126 c_u_x3972_ 1
     x1126 c_u_x3973_ 1
     x1126 c_u_x3974_ 1
     x1126 c_u_x3975_ 1
     x1126 c_u_x4005_ 1
     x1127 c_e_x2553_ -1
     x1127 c_u_x2651_ -1
     x1127 c_u_x3927_ 1
     x1127 c_u_x3954_ 1
     x1127 c_u_x3955_ 1
     x1127 c_u_x3959_ 1
     x1127 c_u_x3960_ 1
     x1127 c_u_x3963_ 1
     x1127 c_u_x3964_ 1
     x1127 c_u_x3965_ 1
     x1127 c_u_x3966_ 1
     x1127 c_u_x3967_ 1
     x1127 c_u_x3968_ 1
     x1127 c_u_x3969_ 1
     x1127 c_u_x3970_ 1
     x1127 c_u_x3971_ 1
     x1127 c_u_x3972_ 1
     x1127 c_u_x3973_ 1
     x1127 c_u_x3974_ 1
     x1127 c_u_x3975_ 1
     x1127 c_u_x4003_ 1
     x1127 c_u_x4004_ 1
     x1127 c_u_x4005_ 1
     x1128 c_e_x2553_ -1
     x1128 c_u_x2652_ -1
     x1128 c_u_x3928_ 1
     x1128 c_u_x3955_ 1
     x1128 c_u_x3960_ 1
     x1128 c_u_x3964_ 1
     x1128 c_u_x3965_ 1
     x1128 c_u_x3966_ 1
     x1128 c_u_x3967_ 1
     x1128 c_u_x3968_ 1
     x1128 c_u_x3969_ 1
     x1128 c_u_x3970_ 1
     x1128 c_u_x3971_ 1
     x1128 c_u_x3972_ 1
     x1128 c_u_x3973_ 1
     x1128 c_u_x3974_ 1
     x1128 c_u_x3975_ 1
     x1128 c_u_x4005_ 1
     x1129 c_e_x2553_ -1
     x1129 c_u_x2653_ -1
     x1129 c_u_x3929_ 1
     x1129 c_u_x3961_ 1
     x1129 c_u_x3965_ 1
     x1129 c_u_x3966_ 1
     x1129 c_u_x3967_ 1
     x1129 c_u_x3968_ 1
     x1129 c_u_x3969_ 1
     x1129 c_u_x3970_ 1
     x1129 c_u_x3971_ 1
     x1129 c_u_x3972_ 1
     x1129 c_u_x3973_ 1
     x1129 c_u_x3974_ 1
     x1129 c_u_x3975_ 1
     x1130 c_e_x2553_ -1
     x1130 c_u_x2654_ -1
     x1130 c_u_x3930_ 1
     x1130 c_u_x3956_ 1
     x1130 c_u_x3961_ 1
     x1130 c_u_x3962_ 1
     x1130 c_u_x3966_ 1
     x1130 c_u_x3967_ 1
     x1130 c_u_x3968_ 1
     x1130 c_u_x3969_ 1
     x1130 c_u_x3970_ 1
     x1130 c_u_x3971_ 1
     x1130 c_u_x3972_ 1
     x1130 c_u_x3973_ 1
     x1130 c_u_x3974_ 1
     x1130 c_u_x3975_ 1
     x1131 c_e_x2553_ -1
     x1131 c_u_x2656_ -1
     x1131 c_u_x3931_ 1
     x1131 c_u_x3952_ 1
     x1131 c_u_x3956_ 1
     x1131 c_u_x3957_ 1
     x1131 c_u_x3961_ 1
     x1131 c_u_x3962_ 1
     x1131 c_u_x3963_ 1
     x1131 c_u_x3967_ 1
     x1131 c_u_x3968_ 1
     x1131 c_u_x3969_ 1
     x1131 c_u_x3970_ 1
     x1131 c_u_x3971_ 1
     x1131 c_u_x3972_ 1
     x1131 c_u_x3973_ 1
     x1131 c_u_x3974_ 1
     x1131 c_u_x3975_ 1
     x1132 c_e_x2553_ -1
     x1132 c_u_x2662_ -1
     x1132 c_u_x3932_ 1
     x1132 c_u_x3954_ 1
     x1132 c_u_x3955_ 1
     x1132 c_u_x3959_ 1
     x1132 c_u_x3960_ 1
     x1132 c_u_x3964_ 1
     x1132 c_u_x3965_ 1
     x1132 c_u_x3966_ 1
     x1132 c_u_x3969_ 1
     x1132 c_u_x3970_ 1
     x1132 c_u_x3971_ 1
     x1132 c_u_x3972_ 1
     x1132 c_u_x3973_ 1
     x1132 c_u_x3974_ 1
     x1132 c_u_x3975_ 1
     x1132 c_u_x4005_ 1
     x1133 c_e_x2553_ -1
     x1133 c_u_x2664_ -1
     x1133 c_u_x3933_ 1
     x1133 c_u_x3955_ 1
     x1133 c_u_x3960_ 1
     x1133 c_u_x3965_ 1
     x1133 c_u_x3966_ 1
     x1133 c_u_x3970_ 1
     x1133 c_u_x3971_ 1
     x1133 c_u_x3972_ 1
     x1133 c_u_x3973_ 1
     x1133 c_u_x3974_ 1
     x1133 c_u_x3975_ 1
     x1134 c_e_x2553_ -1
     x1134 c_u_x2666_ -1
     x1134 c_u_x3934_ 1
     x1134 c_u_x3966_ 1
     x1134 c_u_x3967_ 1
     x1134 c_u_x3971_ 1
     x1134 c_u_x3972_ 1
     x1134 c_u_x3973_ 1
     x1134 c_u_x3974_ 1
     x1134 c_u_x3975_ 1
     x1135 c_e_x2553_ -1
     x1135 c_u_x2668_ -1
     x1135 c_u_x3935_ 1
     x1135 c_u_x3956_ 1
     x1135 c_u_x3961_ 1
     x1135 c_u_x3967_ 1
     x1135 c_u_x3968_ 1
     x1135 c_u_x3972_ 1
     x1135 c_u_x3973_ 1
     x1135 c_u_x3974_ 1
     x1135 c_u_x3975_ 1
     x1136 c_e_x2553_ -1
     x1136 c_u_x2670_ -1
     x1136 c_u_x3936_ 1
     x1136 c_u_x3952_ 1
     x1136 c_u_x3956_ 1
     x1136 c_u_x3957_ 1
     x1136 c_u_x3961_ 1
     x1136 c_u_x3962_ 1
     x1136 c_u_x3967_ 1
     x1136 c_u_x3968_ 1
     x1136 c_u_x3969_ 1
     x1136 c_u_x3972_ 1
     x1136 c_u_x3973_ 1
     x1136 c_u_x3974_ 1
     x1136 c_u_x3975_ 1
     x1137 c_e_x2553_ -1
     x1137 c_u_x2680_ -1
     x1137 c_u_x3937_ 1
     x1137 c_u_x3953_ 1
     x1137 c_u_x3954_ 1
     x1137 c_u_x3955_ 1
     x1137 c_u_x3959_ 1
     x1137 c_u_x3960_ 1
     x1137 c_u_x3964_ 1
     x1137 c_u_x3965_ 1
     x1137 c_u_x3966_ 1
     x1137 c_u_x3970_ 1
     x1137 c_u_x3971_ 1
     x1137 c_u_x3973_ 1
     x1137 c_u_x3974_ 1
     x1137 c_u_x3975_ 1
     x1138 c_e_x2553_ -1
     x1138 c_u_x2682_ -1
     x1138 c_u_x2774_ -1
     x1138 c_u_x3938_ 1
     x1138 c_u_x3954_ 1
     x1138 c_u_x3955_ 1
     x1138 c_u_x3960_ 1
     x1138 c_u_x3965_ 1
     x1138 c_u_x3966_ 1
     x1138 c_u_x3971_ 1
     x1138 c_u_x3974_ 1
     x1138 c_u_x3975_ 1
     x1139 c_e_x2553_ -1
     x1139 c_u_x2684_ -1
     x1139 c_u_x3939_ 1
     x1139 c_u_x3955_ 1
     x1139 c_u_x3966_ 1
     x1139 c_u_x3975_ 1
     x1140 c_e_x2553_ -1
     x1140 c_u_x2686_ -1
     x1140 c_u_x2746_ -1
     x1140 c_u_x2752_ -1
     x1140 c_u_x3940_ 1
     x1140 c_u_x3952_ 1
     x1140 c_u_x3956_ 1
     x1140 c_u_x3961_ 1
     x1140 c_u_x3967_ 1
     x1140 c_u_x3972_ 1
     x1141 c_e_x2553_ -1
     x1141 c_u_x2688_ -1
     x1141 c_u_x2767_ -1
     x1141 c_u_x3941_ 1
     x1141 c_u_x3952_ 1
     x1141 c_u_x3953_ 1
     x1141 c_u_x3956_ 1
     x1141 c_u_x3957_ 1
     x1141 c_u_x3961_ 1
     x1141 c_u_x3962_ 1
     x1141 c_u_x3967_ 1
     x1141 c_u_x3968_ 1
     x1141 c_u_x3972_ 1
     x1141 c_u_x3973_ 1
     x1142 c_e_x2553_ -1
     x1142 c_u_x2700_ -1
     x1142 c_u_x3942_ 1
     x1142 c_u_x3952_ 1
     x1142 c_u_x3953_ 1
     x1142 c_u_x3954_ 1
     x1142 c_u_x3955_ 1
     x1142 c_u_x3958_ 1
     x1142 c_u_x3959_ 1
     x1142 c_u_x3960_ 1
     x1142 c_u_x3964_ 1
     x1142 c_u_x3965_ 1
     x1142 c_u_x3966_ 1
     x1142 c_u_x3970_ 1
     x1142 c_u_x3971_ 1
     x1142 c_u_x3974_ 1
     x1142 c_u_x3975_ 1
     x1143 c_e_x2553_ -1
     x1143 c_u_x2702_ -1
     x1143 c_u_x2774_ -1
     x1143 c_u_x3943_ 1
     x1143 c_u_x3952_ 1
     x1143 c_u_x3953_ 1
     x1143 c_u_x3954_ 1
     x1143 c_u_x3955_ 1
     x1143 c_u_x3959_ 1
     x1143 c_u_x3960_ 1
     x1143 c_u_x3965_ 1
     x1143 c_u_x3966_ 1
     x1143 c_u_x3971_ 1
     x1143 c_u_x3975_ 1
     x1144 c_e_x2553_ -1
     x1144 c_u_x2704_ -1
     x1144 c_u_x2740_ -1
     x1144 c_u_x3944_ 1
     x1144 c_u_x3952_ 1
     x1144 c_u_x3953_ 1
     x1144 c_u_x3954_ 1
     x1144 c_u_x3955_ 1
     x1144 c_u_x3956_ 1
     x1144 c_u_x3960_ 1
     x1144 c_u_x3966_ 1
     x1145 c_e_x2553_ -1
     x1145 c_u_x2706_ -1
     x1145 c_u_x2746_ -1
     x1145 c_u_x2752_ -1
     x1145 c_u_x3945_ 1
     x1145 c_u_x3952_ 1
     x1145 c_u_x3953_ 1
     x1145 c_u_x3954_ 1
     x1145 c_u_x3955_ 1
     x1145 c_u_x3956_ 1
     x1145 c_u_x3957_ 1
     x1145 c_u_x3961_ 1
     x1145 c_u_x3967_ 1
     x1146 c_e_x2553_ -1
     x1146 c_u_x2708_ -1
     x1146 c_u_x3946_ 1
     x1146 c_u_x3949_ 1
     x1146 c_u_x3952_ 1
     x1146 c_u_x3953_ 1
     x1146 c_u_x3954_ 1
     x1146 c_u_x3955_ 1
     x1146 c_u_x3956_ 1
     x1146 c_u_x3957_ 1
     x1146 c_u_x3958_ 1
     x1146 c_u_x3961_ 1
     x1146 c_u_x3962_ 1
     x1146 c_u_x3967_ 1
     x1146 c_u_x3968_ 1
     x1146 c_u_x3972_ 1
     x1147 c_e_x2553_ -1
     x1147 c_u_x2720_ -1
     x1147 c_u_x2738_ -1
     x1147 c_u_x3947_ 1
     x1147 c_u_x3950_ 1
     x1147 c_u_x3952_ 1
     x1147 c_u_x3953_ 1
     x1147 c_u_x3954_ 1
     x1147 c_u_x3955_ 1
     x1147 c_u_x3956_ 1
     x1147 c_u_x3957_ 1
     x1147 c_u_x3958_ 1
     x1147 c_u_x3959_ 1
     x1147 c_u_x3960_ 1
     x1147 c_u_x3964_ 1
     x1147 c_u_x3965_ 1
     x1147 c_u_x3966_ 1
     x1147 c_u_x3971_ 1
     x1147 c_u_x3975_ 1
     x1148 c_e_x2553_ -1
     x1148 c_u_x2722_ -1
     x1148 c_u_x2740_ -1
     x1148 c_u_x2748_ -1
     x1148 c_u_x2765_ -1
     x1148 c_u_x3948_ 1
     x1148 c_u_x3951_ 1
     x1148 c_u_x3952_ 1
     x1148 c_u_x3953_ 1
     x1148 c_u_x3954_ 1
     x1148 c_u_x3955_ 1
     x1148 c_u_x3956_ 1
     x1148 c_u_x3957_ 1
     x1148 c_u_x3958_ 1
     x1148 c_u_x3959_ 1
     x1148 c_u_x3960_ 1
     x1148 c_u_x3961_ 1
     x1148 c_u_x3965_ 1
     x1148 c_u_x3966_ 1
     x1149 c_e_x2555_ -1
     x1149 c_u_x2652_ -1
     x1149 c_u_x3952_ 1
     x1149 c_u_x3982_ 1
     x1149 c_u_x3986_ 1
     x1149 c_u_x3987_ 1
     x1149 c_u_x3990_ 1
     x1149 c_u_x3991_ 1
     x1149 c_u_x3992_ 1
     x1149 c_u_x3993_ 1
     x1149 c_u_x3994_ 1
     x1149 c_u_x3995_ 1
     x1149 c_u_x3996_ 1
     x1149 c_u_x3997_ 1
     x1149 c_u_x3998_ 1
     x1149 c_u_x3999_ 1
     x1149 c_u_x4000_ 1
     x1149 c_u_x4001_ 1
     x1149 c_u_x4002_ 1
     x1149 c_u_x4031_ 1
     x1149 c_u_x4032_ 1
     x1149 c_u_x4033_ 1
     x1150 c_e_x2555_ -1
     x1150 c_u_x2653_ -1
     x1150 c_u_x3953_ 1
     x1150 c_u_x3987_ 1
     x1150 c_u_x3991_ 1
     x1150 c_u_x3992_ 1
     x1150 c_u_x3993_ 1
     x1150 c_u_x3994_ 1
     x1150 c_u_x3995_ 1
     x1150 c_u_x3996_ 1
     x1150 c_u_x3997_ 1
     x1150 c_u_x3998_ 1
     x1150 c_u_x3999_ 1
     x1150 c_u_x4000_ 1
     x1150 c_u_x4001_ 1
     x1150 c_u_x4002_ 1
     x1151 c_e_x2555_ -1
     x1151 c_u_x2654_ -1
     x1151 c_u_x3954_ 1
     x1151 c_u_x3988_ 1
     x1151 c_u_x3992_ 1
     x1151 c_u_x3993_ 1
     x1151 c_u_x3994_ 1
     x1151 c_u_x3995_ 1
     x1151 c_u_x3996_ 1
     x1151 c_u_x3997_ 1
     x1151 c_u_x3998_ 1
     x1151 c_u_x3999_ 1
     x1151 c_u_x4000_ 1
     x1151 c_u_x4001_ 1
     x1151 c_u_x4002_ 1
     x1152 c_e_x2555_ -1
     x1152 c_u_x2656_ -1
     x1152 c_u_x3955_ 1
     x1152 c_u_x3983_ 1
     x1152 c_u_x3988_ 1
     x1152 c_u_x3989_ 1
     x1152 c_u_x3993_ 1
     x1152 c_u_x3994_ 1
     x1152 c_u_x3995_ 1
     x1152 c_u_x3996_ 1
     x1152 c_u_x3997_ 1
     x1152 c_u_x3998_ 1
     x1152 c_u_x3999_ 1
     x1152 c_u_x4000_ 1
     x1152 c_u_x4001_ 1
     x1152 c_u_x4002_ 1
     x1153 c_e_x2555_ -1
     x1153 c_u_x2662_ -1
     x1153 c_u_x3956_ 1
     x1153 c_u_x3981_ 1
     x1153 c_u_x3982_ 1
     x1153 c_u_x3985_ 1
     x1153 c_u_x3986_ 1
     x1153 c_u_x3987_ 1
     x1153 c_u_x3990_ 1
     x1153 c_u_x3991_ 1
     x1153 c_u_x3992_ 1
     x1153 c_u_x3994_ 1
     x1153 c_u_x3995_ 1
     x1153 c_u_x3996_ 1
     x1153 c_u_x3997_ 1
     x1153 c_u_x3998_ 1
     x1153 c_u_x3999_ 1
     x1153 c_u_x4000_ 1
     x1153 c_u_x4001_ 1
     x1153 c_u_x4002_ 1
     x1153 c_u_x4030_ 1
     x1153 c_u_x4031_ 1
     x1153 c_u_x4032_ 1
     x1153 c_u_x4033_ 1
     x1154 c_e_x2555_ -1
     x1154 c_u_x2664_ -1
     x1154 c_u_x3957_ 1
     x1154 c_u_x3982_ 1
     x1154 c_u_x3986_ 1
     x1154 c_u_x3987_ 1
     x1154 c_u_x3991_ 1
     x1154 c_u_x3992_ 1
     x1154 c_u_x3995_ 1
     x1154 c_u_x3996_ 1
     x1154 c_u_x3997_ 1
     x1154 c_u_x3998_ 1
     x1154 c_u_x3999_ 1
     x1154 c_u_x4000_ 1
     x1154 c_u_x4001_ 1
     x1154 c_u_x4002_ 1
     x1155 c_e_x2555_ -1
     x1155 c_u_x2666_ -1
     x1155 c_u_x3958_ 1
     x1155 c_u_x3987_ 1
     x1155 c_u_x3992_ 1
     x1155 c_u_x3996_ 1
     x1155 c_u_x3997_ 1
     x1155 c_u_x3998_ 1
     x1155 c_u_x3999_ 1
     x1155 c_u_x4000_ 1
     x1155 c_u_x4001_ 1
     x1155 c_u_x4002_ 1
     x1156 c_e_x2555_ -1
     x1156 c_u_x2668_ -1
     x1156 c_u_x3959_ 1
     x1156 c_u_x3993_ 1
     x1156 c_u_x3997_ 1
     x1156 c_u_x3998_ 1
     x1156 c_u_x3999_ 1
     x1156 c_u_x4000_ 1
     x1156 c_u_x4001_ 1
     x1156 c_u_x4002_ 1
     x1157 c_e_x2555_ -1
     x1157 c_u_x2670_ -1
     x1157 c_u_x3960_ 1
     x1157 c_u_x3983_ 1
     x1157 c_u_x3988_ 1
     x1157 c_u_x3993_ 1
     x1157 c_u_x3994_ 1
     x1157 c_u_x3998_ 1
     x1157 c_u_x3999_ 1
     x1157 c_u_x4000_ 1
     x1157 c_u_x4001_ 1
     x1157 c_u_x4002_ 1
     x1158 c_e_x2555_ -1
     x1158 c_u_x2680_ -1
     x1158 c_u_x3961_ 1
     x1158 c_u_x3980_ 1
     x1158 c_u_x3981_ 1
     x1158 c_u_x3982_ 1
     x1158 c_u_x3985_ 1
     x1158 c_u_x3986_ 1
     x1158 c_u_x3987_ 1
     x1158 c_u_x3990_ 1
     x1158 c_u_x3991_ 1
     x1158 c_u_x3992_ 1
     x1158 c_u_x3995_ 1
     x1158 c_u_x3996_ 1
     x1158 c_u_x3997_ 1
     x1158 c_u_x3999_ 1
     x1158 c_u_x4000_ 1
     x1158 c_u_x4001_ 1
     x1158 c_u_x4002_ 1
     x1158 c_u_x4030_ 1
     x1158 c_u_x4031_ 1
     x1159 c_e_x2555_ -1
     x1159 c_u_x2682_ -1
     x1159 c_u_x2774_ -1
     x1159 c_u_x3962_ 1
     x1159 c_u_x3981_ 1
     x1159 c_u_x3982_ 1
     x1159 c_u_x3986_ 1
     x1159 c_u_x3987_ 1
     x1159 c_u_x3991_ 1
     x1159 c_u_x3992_ 1
     x1159 c_u_x3996_ 1
     x1159 c_u_x3997_ 1
     x1159 c_u_x4000_ 1
     x1159 c_u_x4001_ 1
     x1159 c_u_x4002_ 1
     x1160 c_e_x2555_ -1
     x1160 c_u_x2684_ -1
     x1160 c_u_x3963_ 1
     x1160 c_u_x3982_ 1
     x1160 c_u_x3987_ 1
     x1160 c_u_x3992_ 1
     x1160 c_u_x3997_ 1
     x1160 c_u_x4001_ 1
     x1160 c_u_x4002_ 1
     x1161 c_e_x2555_ -1
     x1161 c_u_x2686_ -1
     x1161 c_u_x2752_ -1
     x1161 c_u_x3964_ 1
     x1161 c_u_x3998_ 1
     x1161 c_u_x4002_ 1
     x1162 c_e_x2555_ -1
     x1162 c_u_x2688_ -1
     x1162 c_u_x2767_ -1
     x1162 c_u_x3965_ 1
     x1162 c_u_x3980_ 1
     x1162 c_u_x3983_ 1
     x1162 c_u_x3988_ 1
     x1162 c_u_x3993_ 1
     x1162 c_u_x3998_ 1
     x1162 c_u_x3999_ 1
     x1163 c_e_x2555_ -1
     x1163 c_u_x2690_ -1
     x1163 c_u_x2767_ -1
     x1163 c_u_x3966_ 1
     x1163 c_u_x3976_ 1
     x1163 c_u_x3980_ 1
     x1163 c_u_x3981_ 1
     x1163 c_u_x3983_ 1
     x1163 c_u_x3984_ 1
     x1163 c_u_x3988_ 1
     x1163 c_u_x3989_ 1
     x1163 c_u_x3993_ 1
     x1163 c_u_x3994_ 1
     x1163 c_u_x3998_ 1
     x1163 c_u_x3999_ 1
     x1163 c_u_x4000_ 1
     x1164 c_e_x2555_ -1
     x1164 c_u_x2700_ -1
     x1164 c_u_x3967_ 1
     x1164 c_u_x3980_ 1
     x1164 c_u_x3981_ 1
     x1164 c_u_x3982_ 1
     x1164 c_u_x3984_ 1
     x1164 c_u_x3985_ 1
     x1164 c_u_x3986_ 1
     x1164 c_u_x3987_ 1
     x1164 c_u_x3990_ 1
     x1164 c_u_x3991_ 1
     x1164 c_u_x3992_ 1
     x1164 c_u_x3995_ 1
     x1164 c_u_x3996_ 1
     x1164 c_u_x3997_ 1
     x1164 c_u_x4000_ 1
     x1164 c_u_x4001_ 1
     x1164 c_u_x4002_ 1
     x1164 c_u_x4030_ 1
     x1164 c_u_x4031_ 1
     x1165 c_e_x2555_ -1
     x1165 c_u_x2702_ -1
     x1165 c_u_x2774_ -1
     x1165 c_u_x3968_ 1
     x1165 c_u_x3980_ 1
     x1165 c_u_x3981_ 1
     x1165 c_u_x3982_ 1
     x1165 c_u_x3985_ 1
     x1165 c_u_x3986_ 1
     x1165 c_u_x3987_ 1
     x1165 c_u_x3991_ 1
     x1165 c_u_x3992_ 1
     x1165 c_u_x3996_ 1
     x1165 c_u_x3997_ 1
     x1165 c_u_x4001_ 1
     x1165 c_u_x4002_ 1
     x1166 c_e_x2555_ -1
     x1166 c_u_x2704_ -1
     x1166 c_u_x2740_ -1
     x1166 c_u_x3969_ 1
     x1166 c_u_x3980_ 1
     x1166 c_u_x3981_ 1
     x1166 c_u_x3982_ 1
     x1166 c_u_x3986_ 1
     x1166 c_u_x3987_ 1
     x1166 c_u_x3992_ 1
     x1166 c_u_x3997_ 1
     x1166 c_u_x4002_ 1
     x1167 c_e_x2555_ -1
     x1167 c_u_x2706_ -1
     x1167 c_u_x2746_ -1
     x1167 c_u_x2752_ -1
     x1167 c_u_x3970_ 1
     x1167 c_u_x3980_ 1
     x1167 c_u_x3981_ 1
     x1167 c_u_x3982_ 1
     x1167 c_u_x3983_ 1
     x1167 c_u_x3987_ 1
     x1168 c_e_x2555_ -1
     x1168 c_u_x2708_ -1
     x1168 c_u_x3971_ 1
     x1168 c_u_x3977_ 1
     x1168 c_u_x3980_ 1
     x1168 c_u_x3981_ 1
     x1168 c_u_x3982_ 1
     x1168 c_u_x3983_ 1
     x1168 c_u_x3984_ 1
     x1168 c_u_x3988_ 1
     x1168 c_u_x3993_ 1
     x1168 c_u_x3998_ 1
     x1169 c_e_x2555_ -1
     x1169 c_u_x2720_ -1
     x1169 c_u_x2738_ -1
     x1169 c_u_x3972_ 1
     x1169 c_u_x3980_ 1
     x1169 c_u_x3981_ 1
     x1169 c_u_x3982_ 1
     x1169 c_u_x3983_ 1
     x1169 c_u_x3984_ 1
     x1169 c_u_x3985_ 1
     x1169 c_u_x3986_ 1
     x1169 c_u_x3987_ 1
     x1169 c_u_x3990_ 1
     x1169 c_u_x3991_ 1
     x1169 c_u_x3992_ 1
     x1169 c_u_x3996_ 1
     x1169 c_u_x3997_ 1
     x1169 c_u_x4001_ 1
     x1169 c_u_x4002_ 1
     x1170 c_e_x2555_ -1
     x1170 c_u_x2722_ -1
     x1170 c_u_x2740_ -1
     x1170 c_u_x2748_ -1
     x1170 c_u_x2765_ -1
     x1170 c_u_x3973_ 1
     x1170 c_u_x3980_ 1
     x1170 c_u_x3981_ 1
     x1170 c_u_x3982_ 1
     x1170 c_u_x3983_ 1
     x1170 c_u_x3984_ 1
     x1170 c_u_x3985_ 1
     x1170 c_u_x3986_ 1
     x1170 c_u_x3987_ 1
     x1170 c_u_x3991_ 1
     x1170 c_u_x3992_ 1
     x1170 c_u_x3997_ 1
     x1170 c_u_x4002_ 1
     x1171 c_e_x2555_ -1
     x1171 c_u_x2724_ -1
     x1171 c_u_x2742_ -1
     x1171 c_u_x2748_ -1
     x1171 c_u_x2765_ -1
     x1171 c_u_x3974_ 1
     x1171 c_u_x3978_ 1
     x1171 c_u_x3980_ 1
     x1171 c_u_x3981_ 1
     x1171 c_u_x3982_ 1
     x1171 c_u_x3983_ 1
     x1171 c_u_x3984_ 1
     x1171 c_u_x3985_ 1
     x1171 c_u_x3986_ 1
     x1171 c_u_x3987_ 1
     x1171 c_u_x3988_ 1
     x1171 c_u_x3992_ 1
     x1172 c_e_x2555_ -1
     x1172 c_u_x2726_ -1
     x1172 c_u_x2750_ -1
     x1172 c_u_x2776_ -1
     x1172 c_u_x2778_ -1
     x1172 c_u_x3975_ 1
     x1172 c_u_x3979_ 1
     x1172 c_u_x3980_ 1
     x1172 c_u_x3981_ 1
     x1172 c_u_x3982_ 1
     x1172 c_u_x3983_ 1
     x1172 c_u_x3984_ 1
     x1172 c_u_x3985_ 1
     x1172 c_u_x3986_ 1
     x1172 c_u_x3987_ 1
     x1172 c_u_x3988_ 1
     x1172 c_u_x3989_ 1
     x1172 c_u_x3993_ 1
     x1172 c_u_x3998_ 1
     x1173 c_e_x2557_ -1
     x1173 c_u_x2653_ -1
     x1173 c_u_x3980_ 1
     x1173 c_u_x4011_ 1
     x1173 c_u_x4015_ 1
     x1173 c_u_x4016_ 1
     x1173 c_u_x4017_ 1
     x1173 c_u_x4018_ 1
     x1173 c_u_x4019_ 1
     x1173 c_u_x4020_ 1
     x1173 c_u_x4021_ 1
     x1173 c_u_x4022_ 1
     x1173 c_u_x4023_ 1
     x1173 c_u_x4024_ 1
     x1173 c_u_x4025_ 1
     x1173 c_u_x4026_ 1
     x1173 c_u_x4027_ 1
     x1173 c_u_x4028_ 1
     x1173 c_u_x4029_ 1
     x1173 c_u_x4057_ 1
     x1173 c_u_x4058_ 1
     x1174 c_e_x2557_ -1
     x1174 c_u_x2654_ -1
     x1174 c_u_x3981_ 1
     x1174 c_u_x4012_ 1
     x1174 c_u_x4016_ 1
     x1174 c_u_x4017_ 1
     x1174 c_u_x4018_ 1
     x1174 c_u_x4019_ 1
     x1174 c_u_x4020_ 1
     x1174 c_u_x4021_ 1
     x1174 c_u_x4022_ 1
     x1174 c_u_x4023_ 1
     x1174 c_u_x4024_ 1
     x1174 c_u_x4025_ 1
     x1174 c_u_x4026_ 1
     x1174 c_u_x4027_ 1
     x1174 c_u_x4028_ 1
     x1174 c_u_x4029_ 1
     x1175 c_e_x2557_ -1
     x1175 c_u_x2656_ -1
     x1175 c_u_x3982_ 1
     x1175 c_u_x4012_ 1
     x1175 c_u_x4013_ 1
     x1175 c_u_x4017_ 1
     x1175 c_u_x4018_ 1
     x1175 c_u_x4019_ 1
     x1175 c_u_x4020_ 1
     x1175 c_u_x4021_ 1
     x1175 c_u_x4022_ 1
     x1175 c_u_x4023_ 1
     x1175 c_u_x4024_ 1
     x1175 c_u_x4025_ 1
     x1175 c_u_x4026_ 1
     x1175 c_u_x4027_ 1
     x1175 c_u_x4028_ 1
     x1175 c_u_x4029_ 1
     x1176 c_e_x2557_ -1
     x1176 c_u_x2664_ -1
     x1176 c_u_x3983_ 1
     x1176 c_u_x4007_ 1
     x1176 c_u_x4010_ 1
     x1176 c_u_x4011_ 1
     x1176 c_u_x4015_ 1
     x1176 c_u_x4016_ 1
     x1176 c_u_x4017_ 1
     x1176 c_u_x4020_ 1
     x1176 c_u_x4021_ 1
     x1176 c_u_x4022_ 1
     x1176 c_u_x4023_ 1
     x1176 c_u_x4024_ 1
     x1176 c_u_x4025_ 1
     x1176 c_u_x4026_ 1
     x1176 c_u_x4027_ 1
     x1176 c_u_x4028_ 1
     x1176 c_u_x4029_ 1
     x1176 c_u_x4057_ 1
     x1176 c_u_x4058_ 1
     x1177 c_e_x2557_ -1
     x1177 c_u_x2666_ -1
     x1177 c_u_x3984_ 1
     x1177 c_u_x4011_ 1
     x1177 c_u_x4016_ 1
     x1177 c_u_x4017_ 1
     x1177 c_u_x4021_ 1
     x1177 c_u_x4022_ 1
     x1177 c_u_x4023_ 1
     x1177 c_u_x4024_ 1
     x1177 c_u_x4025_ 1
     x1177 c_u_x4026_ 1
     x1177 c_u_x4027_ 1
     x1177 c_u_x4028_ 1
     x1177 c_u_x4029_ 1
     x1178 c_e_x2557_ -1
     x1178 c_u_x2668_ -1
     x1178 c_u_x3985_ 1
     x1178 c_u_x4017_ 1
     x1178 c_u_x4018_ 1
     x1178 c_u_x4022_ 1
     x1178 c_u_x4023_ 1
     x1178 c_u_x4024_ 1
     x1178 c_u_x4025_ 1
     x1178 c_u_x4026_ 1
     x1178 c_u_x4027_ 1
     x1178 c_u_x4028_ 1
     x1178 c_u_x4029_ 1
     x1179 c_e_x2557_ -1
     x1179 c_u_x2670_ -1
     x1179 c_u_x3986_ 1
     x1179 c_u_x4012_ 1
     x1179 c_u_x4018_ 1
     x1179 c_u_x4019_ 1
     x1179 c_u_x4023_ 1
     x1179 c_u_x4024_ 1
     x1179 c_u_x4025_ 1
     x1179 c_u_x4026_ 1
     x1179 c_u_x4027_ 1
     x1179 c_u_x4028_ 1
     x1179 c_u_x4029_ 1
     x1180 c_e_x2557_ -1
     x1180 c_u_x2672_ -1
     x1180 c_u_x3987_ 1
     x1180 c_u_x4008_ 1
     x1180 c_u_x4012_ 1
     x1180 c_u_x4013_ 1
     x1180 c_u_x4018_ 1
     x1180 c_u_x4019_ 1
     x1180 c_u_x4020_ 1
     x1180 c_u_x4024_ 1
     x1180 c_u_x4025_ 1
     x1180 c_u_x4026_ 1
     x1180 c_u_x4027_ 1
     x1180 c_u_x4028_ 1
     x1180 c_u_x4029_ 1
     x1181 c_e_x2557_ -1
     x1181 c_u_x2682_ -1
     x1181 c_u_x2774_ -1
     x1181 c_u_x3988_ 1
     x1181 c_u_x4006_ 1
     x1181 c_u_x4007_ 1
     x1181 c_u_x4010_ 1
     x1181 c_u_x4011_ 1
     x1181 c_u_x4015_ 1
     x1181 c_u_x4016_ 1
     x1181 c_u_x4017_ 1
     x1181 c_u_x4021_ 1
     x1181 c_u_x4022_ 1
     x1181 c_u_x4023_ 1
     x1181 c_u_x4025_ 1
     x1181 c_u_x4026_ 1
     x1181 c_u_x4027_ 1
     x1181 c_u_x4028_ 1
     x1181 c_u_x4029_ 1
     x1182 c_e_x2557_ -1
     x1182 c_u_x2684_ -1
     x1182 c_u_x3989_ 1
     x1182 c_u_x4007_ 1
     x1182 c_u_x4011_ 1
     x1182 c_u_x4016_ 1
     x1182 c_u_x4017_ 1
     x1182 c_u_x4022_ 1
     x1182 c_u_x4023_ 1
     x1182 c_u_x4026_ 1
     x1182 c_u_x4027_ 1
     x1182 c_u_x4028_ 1
     x1182 c_u_x4029_ 1
     x1183 c_e_x2557_ -1
     x1183 c_u_x2686_ -1
     x1183 c_u_x2752_ -1
     x1183 c_u_x3990_ 1
     x1183 c_u_x4017_ 1
     x1183 c_u_x4023_ 1
     x1183 c_u_x4027_ 1
     x1183 c_u_x4028_ 1
     x1183 c_u_x4029_ 1
     x1184 c_e_x2557_ -1
     x1184 c_u_x2688_ -1
     x1184 c_u_x2767_ -1
     x1184 c_u_x3991_ 1
     x1184 c_u_x4012_ 1
     x1184 c_u_x4018_ 1
     x1184 c_u_x4024_ 1
     x1184 c_u_x4028_ 1
     x1184 c_u_x4029_ 1
     x1185 c_e_x2557_ -1
     x1185 c_u_x2690_ -1
     x1185 c_u_x2767_ -1
     x1185 c_u_x3992_ 1
     x1185 c_u_x4006_ 1
     x1185 c_u_x4008_ 1
     x1185 c_u_x4012_ 1
     x1185 c_u_x4013_ 1
     x1185 c_u_x4018_ 1
     x1185 c_u_x4019_ 1
     x1185 c_u_x4024_ 1
     x1185 c_u_x4025_ 1
     x1185 c_u_x4028_ 1
     x1185 c_u_x4029_ 1
     x1186 c_e_x2557_ -1
     x1186 c_u_x2702_ -1
     x1186 c_u_x2774_ -1
     x1186 c_u_x3993_ 1
     x1186 c_u_x4006_ 1
     x1186 c_u_x4007_ 1
     x1186 c_u_x4009_ 1
     x1186 c_u_x4010_ 1
     x1186 c_u_x4011_ 1
     x1186 c_u_x4015_ 1
     x1186 c_u_x4016_ 1
     x1186 c_u_x4017_ 1
     x1186 c_u_x4021_ 1
     x1186 c_u_x4022_ 1
     x1186 c_u_x4023_ 1
     x1186 c_u_x4026_ 1
     x1186 c_u_x4027_ 1
     x1186 c_u_x4028_ 1
     x1186 c_u_x4029_ 1
     x1187 c_e_x2557_ -1
     x1187 c_u_x2704_ -1
     x1187 c_u_x2740_ -1
     x1187 c_u_x3994_ 1
     x1187 c_u_x4006_ 1
     x1187 c_u_x4007_ 1
     x1187 c_u_x4010_ 1
     x1187 c_u_x4011_ 1
     x1187 c_u_x4016_ 1
     x1187 c_u_x4017_ 1
     x1187 c_u_x4022_ 1
     x1187 c_u_x4023_ 1
     x1187 c_u_x4027_ 1
     x1187 c_u_x4029_ 1
     x1188 c_e_x2557_ -1
     x1188 c_u_x2706_ -1
     x1188 c_u_x2746_ -1
     x1188 c_u_x2752_ -1
     x1188 c_u_x3995_ 1
     x1188 c_u_x4006_ 1
     x1188 c_u_x4007_ 1
     x1188 c_u_x4011_ 1
     x1188 c_u_x4017_ 1
     x1188 c_u_x4023_ 1
     x1189 c_e_x2557_ -1
     x1189 c_u_x2708_ -1
     x1189 c_u_x3996_ 1
     x1189 c_u_x4006_ 1
     x1189 c_u_x4007_ 1
     x1189 c_u_x4008_ 1
     x1189 c_u_x4012_ 1
     x1189 c_u_x4018_ 1
     x1190 c_e_x2557_ -1
     x1190 c_u_x2710_ -1
     x1190 c_u_x2756_ -1
     x1190 c_u_x3997_ 1
     x1190 c_u_x4003_ 1
     x1190 c_u_x4006_ 1
     x1190 c_u_x4007_ 1
     x1190 c_u_x4008_ 1
     x1190 c_u_x4009_ 1
     x1190 c_u_x4012_ 1
     x1190 c_u_x4013_ 1
     x1190 c_u_x4018_ 1
     x1190 c_u_x4019_ 1
     x1190 c_u_x4024_ 1
     x1190 c_u_x4028_ 1
     x1191 c_e_x2557_ -1
     x1191 c_u_x2720_ -1
     x1191 c_u_x2738_ -1
     x1191 c_u_x3998_ 1
     x1191 c_u_x4006_ 1
     x1191 c_u_x4007_ 1
     x1191 c_u_x4008_ 1
     x1191 c_u_x4009_ 1
     x1191 c_u_x4010_ 1
     x1191 c_u_x4011_ 1
     x1191 c_u_x4014_ 1
     x1191 c_u_x4015_ 1
     x1191 c_u_x4016_ 1
     x1191 c_u_x4017_ 1
     x1191 c_u_x4021_ 1
     x1191 c_u_x4022_ 1
     x1191 c_u_x4023_ 1
     x1191 c_u_x4026_ 1
     x1191 c_u_x4027_ 1
     x1191 c_u_x4029_ 1
     x1191 c_u_x4056_ 1
     x1192 c_e_x2557_ -1
     x1192 c_u_x2722_ -1
     x1192 c_u_x2740_ -1
     x1192 c_u_x2748_ -1
     x1192 c_u_x3999_ 1
     x1192 c_u_x4006_ 1
     x1192 c_u_x4007_ 1
     x1192 c_u_x4008_ 1
     x1192 c_u_x4009_ 1
     x1192 c_u_x4010_ 1
     x1192 c_u_x4011_ 1
     x1192 c_u_x4015_ 1
     x1192 c_u_x4016_ 1
     x1192 c_u_x4017_ 1
     x1192 c_u_x4022_ 1
     x1192 c_u_x4023_ 1
     x1192 c_u_x4027_ 1
     x1193 c_e_x2557_ -1
     x1193 c_u_x2724_ -1
     x1193 c_u_x2742_ -1
     x1193 c_u_x2748_ -1
     x1193 c_u_x2765_ -1
     x1193 c_u_x4000_ 1
     x1193 c_u_x4006_ 1
     x1193 c_u_x4007_ 1
     x1193 c_u_x4008_ 1
     x1193 c_u_x4009_ 1
     x1193 c_u_x4010_ 1
     x1193 c_u_x4011_ 1
     x1193 c_u_x4012_ 1
     x1193 c_u_x4016_ 1
     x1193 c_u_x4017_ 1
     x1193 c_u_x4023_ 1
     x1194 c_e_x2557_ -1
     x1194 c_u_x2726_ -1
     x1194 c_u_x2750_ -1
     x1194 c_u_x2776_ -1
     x1194 c_u_x2778_ -1
     x1194 c_u_x4001_ 1
     x1194 c_u_x4004_ 1
     x1194 c_u_x4006_ 1
     x1194 c_u_x4007_ 1
     x1194 c_u_x4008_ 1
     x1194 c_u_x4009_ 1
     x1194 c_u_x4010_ 1
     x1194 c_u_x4011_ 1
     x1194 c_u_x4012_ 1
     x1194 c_u_x4013_ 1
     x1194 c_u_x4017_ 1
     x1194 c_u_x4018_ 1
     x1195 c_e_x2557_ -1
     x1195 c_u_x2728_ -1
     x1195 c_u_x2756_ -1
     x1195 c_u_x2763_ -1
     x1195 c_u_x2769_ -1
     x1195 c_u_x2776_ -1
     x1195 c_u_x4002_ 1
     x1195 c_u_x4005_ 1
     x1195 c_u_x4006_ 1
     x1195 c_u_x4007_ 1
     x1195 c_u_x4008_ 1
     x1195 c_u_x4009_ 1
     x1195 c_u_x4010_ 1
     x1195 c_u_x4011_ 1
     x1195 c_u_x4012_ 1
     x1195 c_u_x4013_ 1
     x1195 c_u_x4014_ 1
     x1195 c_u_x4018_ 1
     x1195 c_u_x4019_ 1
     x1195 c_u_x4024_ 1
     x1196 c_e_x2559_ -1
     x1196 c_u_x2654_ -1
     x1196 c_u_x4006_ 1
     x1196 c_u_x4037_ 1
     x1196 c_u_x4041_ 1
     x1196 c_u_x4042_ 1
     x1196 c_u_x4043_ 1
     x1196 c_u_x4044_ 1
     x1196 c_u_x4045_ 1
     x1196 c_u_x4046_ 1
     x1196 c_u_x4047_ 1
     x1196 c_u_x4048_ 1
     x1196 c_u_x4049_ 1
     x1196 c_u_x4050_ 1
     x1196 c_u_x4051_ 1
     x1196 c_u_x4052_ 1
     x1196 c_u_x4053_ 1
     x1196 c_u_x4054_ 1
     x1196 c_u_x4055_ 1
     x1197 c_e_x2559_ -1
     x1197 c_u_x2656_ -1
     x1197 c_u_x4007_ 1
     x1197 c_u_x4038_ 1
     x1197 c_u_x4042_ 1
     x1197 c_u_x4043_ 1
     x1197 c_u_x4044_ 1
     x1197 c_u_x4045_ 1
     x1197 c_u_x4046_ 1
     x1197 c_u_x4047_ 1
     x1197 c_u_x4048_ 1
     x1197 c_u_x4049_ 1
     x1197 c_u_x4050_ 1
     x1197 c_u_x4051_ 1
     x1197 c_u_x4052_ 1
     x1197 c_u_x4053_ 1
     x1197 c_u_x4054_ 1
     x1197 c_u_x4055_ 1
     x1198 c_e_x2559_ -1
     x1198 c_u_x2666_ -1
     x1198 c_u_x4008_ 1
     x1198 c_u_x4036_ 1
     x1198 c_u_x4037_ 1
     x1198 c_u_x4041_ 1
     x1198 c_u_x4042_ 1
     x1198 c_u_x4045_ 1
     x1198 c_u_x4046_ 1
     x1198 c_u_x4047_ 1
     x1198 c_u_x4048_ 1
     x1198 c_u_x4049_ 1
     x1198 c_u_x4050_ 1
     x1198 c_u_x4051_ 1
     x1198 c_u_x4052_ 1
     x1198 c_u_x4053_ 1
     x1198 c_u_x4054_ 1
     x1198 c_u_x4055_ 1
     x1199 c_e_x2559_ -1
     x1199 c_u_x2668_ -1
     x1199 c_u_x4009_ 1
     x1199 c_u_x4037_ 1
     x1199 c_u_x4042_ 1
     x1199 c_u_x4046_ 1
     x1199 c_u_x4047_ 1
     x1199 c_u_x4048_ 1
     x1199 c_u_x4049_ 1
     x1199 c_u_x4050_ 1
     x1199 c_u_x4051_ 1
     x1199 c_u_x4052_ 1
     x1199 c_u_x4053_ 1
     x1199 c_u_x4054_ 1
     x1199 c_u_x4055_ 1
     x1200 c_e_x2559_ -1
     x1200 c_u_x2670_ -1
     x1200 c_u_x4010_ 1
     x1200 c_u_x4043_ 1
     x1200 c_u_x4047_ 1
     x1200 c_u_x4048_ 1
     x1200 c_u_x4049_ 1
     x1200 c_u_x4050_ 1
     x1200 c_u_x4051_ 1
     x1200 c_u_x4052_ 1
     x1200 c_u_x4053_ 1
     x1200 c_u_x4054_ 1
     x1200 c_u_x4055_ 1
     x1201 c_e_x2559_ -1
     x1201 c_u_x2672_ -1
     x1201 c_u_x4011_ 1
     x1201 c_u_x4038_ 1
     x1201 c_u_x4043_ 1
     x1201 c_u_x4044_ 1
     x1201 c_u_x4048_ 1
     x1201 c_u_x4049_ 1
     x1201 c_u_x4050_ 1
     x1201 c_u_x4051_ 1
     x1201 c_u_x4052_ 1
     x1201 c_u_x4053_ 1
     x1201 c_u_x4054_ 1
     x1201 c_u_x4055_ 1
     x1202 c_e_x2559_ -1
     x1202 c_u_x2682_ -1
     x1202 c_u_x2774_ -1
     x1202 c_u_x4012_ 1
     x1202 c_u_x4035_ 1
     x1202 c_u_x4036_ 1
     x1202 c_u_x4037_ 1
     x1202 c_u_x4040_ 1
     x1202 c_u_x4041_ 1
     x1202 c_u_x4042_ 1
     x1202 c_u_x4045_ 1
     x1202 c_u_x4046_ 1
     x1202 c_u_x4047_ 1
     x1202 c_u_x4049_ 1
     x1202 c_u_x4050_ 1
     x1202 c_u_x4051_ 1
     x1202 c_u_x4052_ 1
     x1202 c_u_x4053_ 1
     x1202 c_u_x4054_ 1
     x1202 c_u_x4055_ 1
     x1203 c_e_x2559_ -1
     x1203 c_u_x2684_ -1
     x1203 c_u_x4013_ 1
     x1203 c_u_x4036_ 1
     x1203 c_u_x4037_ 1
     x1203 c_u_x4041_ 1
     x1203 c_u_x4042_ 1
     x1203 c_u_x4046_ 1
     x1203 c_u_x4047_ 1
     x1203 c_u_x4050_ 1
     x1203 c_u_x4051_ 1
     x1203 c_u_x4052_ 1
     x1203 c_u_x4053_ 1
     x1203 c_u_x4054_ 1
     x1203 c_u_x4055_ 1
     x1204 c_e_x2559_ -1
     x1204 c_u_x2686_ -1
     x1204 c_u_x2746_ -1
     x1204 c_u_x2752_ -1
     x1204 c_u_x4014_ 1
     x1204 c_u_x4037_ 1
     x1204 c_u_x4042_ 1
     x1204 c_u_x4047_ 1
     x1204 c_u_x4051_ 1
     x1204 c_u_x4052_ 1
     x1204 c_u_x4053_ 1
     x1204 c_u_x4054_ 1
     x1204 c_u_x4055_ 1
     x1205 c_e_x2559_ -1
     x1205 c_u_x2688_ -1
     x1205 c_u_x2767_ -1
     x1205 c_u_x4015_ 1
     x1205 c_u_x4048_ 1
     x1205 c_u_x4052_ 1
     x1205 c_u_x4053_ 1
     x1205 c_u_x4054_ 1
     x1205 c_u_x4055_ 1
     x1206 c_e_x2559_ -1
     x1206 c_u_x2690_ -1
     x1206 c_u_x2767_ -1
     x1206 c_u_x4016_ 1
     x1206 c_u_x4038_ 1
     x1206 c_u_x4043_ 1
     x1206 c_u_x4048_ 1
     x1206 c_u_x4049_ 1
     x1206 c_u_x4053_ 1
     x1206 c_u_x4054_ 1
     x1206 c_u_x4055_ 1
     x1207 c_e_x2559_ -1
     x1207 c_u_x2692_ -1
     x1207 c_u_x2744_ -1
     x1207 c_u_x4017_ 1
     x1207 c_u_x4030_ 1
     x1207 c_u_x4034_ 1
     x1207 c_u_x4038_ 1
     x1207 c_u_x4039_ 1
     x1207 c_u_x4043_ 1
     x1207 c_u_x4044_ 1
     x1207 c_u_x4048_ 1
     x1207 c_u_x4049_ 1
     x1207 c_u_x4050_ 1
     x1207 c_u_x4053_ 1
     x1207 c_u_x4054_ 1
     x1207 c_u_x4055_ 1
     x1208 c_e_x2559_ -1
     x1208 c_u_x2702_ -1
     x1208 c_u_x2774_ -1
     x1208 c_u_x4018_ 1
     x1208 c_u_x4034_ 1
     x1208 c_u_x4035_ 1
     x1208 c_u_x4036_ 1
     x1208 c_u_x4037_ 1
     x1208 c_u_x4040_ 1
     x1208 c_u_x4041_ 1
     x1208 c_u_x4042_ 1
     x1208 c_u_x4045_ 1
     x1208 c_u_x4046_ 1
     x1208 c_u_x4047_ 1
     x1208 c_u_x4050_ 1
     x1208 c_u_x4051_ 1
     x1208 c_u_x4052_ 1
     x1208 c_u_x4053_ 1
     x1208 c_u_x4054_ 1
     x1208 c_u_x4055_ 1
     x1209 c_e_x2559_ -1
     x1209 c_u_x2704_ -1
     x1209 c_u_x2740_ -1
     x1209 c_u_x4019_ 1
     x1209 c_u_x4035_ 1
     x1209 c_u_x4036_ 1
     x1209 c_u_x4037_ 1
     x1209 c_u_x4041_ 1
     x1209 c_u_x4042_ 1
     x1209 c_u_x4046_ 1
     x1209 c_u_x4047_ 1
     x1209 c_u_x4051_ 1
     x1209 c_u_x4052_ 1
     x1209 c_u_x4054_ 1
     x1209 c_u_x4055_ 1
     x1210 c_e_x2559_ -1
     x1210 c_u_x2706_ -1
     x1210 c_u_x2746_ -1
     x1210 c_u_x2752_ -1
     x1210 c_u_x4020_ 1
     x1210 c_u_x4036_ 1
     x1210 c_u_x4037_ 1
     x1210 c_u_x4042_ 1
     x1210 c_u_x4047_ 1
     x1210 c_u_x4052_ 1
     x1210 c_u_x4055_ 1
     x1211 c_e_x2559_ -1
     x1211 c_u_x2708_ -1
     x1211 c_u_x4021_ 1
     x1211 c_u_x4037_ 1
     x1212 c_e_x2559_ -1
     x1212 c_u_x2710_ -1
     x1212 c_u_x2756_ -1
     x1212 c_u_x4022_ 1
     x1212 c_u_x4034_ 1
     x1212 c_u_x4038_ 1
     x1212 c_u_x4043_ 1
     x1212 c_u_x4048_ 1
     x1212 c_u_x4053_ 1
     x1213 c_e_x2559_ -1
     x1213 c_u_x2712_ -1
     x1213 c_u_x4023_ 1
     x1213 c_u_x4031_ 1
     x1213 c_u_x4034_ 1
     x1213 c_u_x4035_ 1
     x1213 c_u_x4038_ 1
     x1213 c_u_x4039_ 1
     x1213 c_u_x4043_ 1
     x1213 c_u_x4044_ 1
     x1213 c_u_x4048_ 1
     x1213 c_u_x4049_ 1
     x1213 c_u_x4053_ 1
     x1213 c_u_x4054_ 1
     x1214 c_e_x2559_ -1
     x1214 c_u_x2722_ -1
     x1214 c_u_x2738_ -1
     x1214 c_u_x2740_ -1
     x1214 c_u_x2748_ -1
     x1214 c_u_x4024_ 1
     x1214 c_u_x4034_ 1
     x1214 c_u_x4035_ 1
     x1214 c_u_x4036_ 1
     x1214 c_u_x4037_ 1
     x1214 c_u_x4040_ 1
     x1214 c_u_x4041_ 1
     x1214 c_u_x4042_ 1
     x1214 c_u_x4046_ 1
     x1214 c_u_x4047_ 1
     x1214 c_u_x4051_ 1
     x1214 c_u_x4052_ 1
     x1214 c_u_x4055_ 1
     x1215 c_e_x2559_ -1
     x1215 c_u_x2724_ -1
     x1215 c_u_x2742_ -1
     x1215 c_u_x2748_ -1
     x1215 c_u_x2765_ -1
     x1215 c_u_x4025_ 1
     x1215 c_u_x4034_ 1
     x1215 c_u_x4035_ 1
     x1215 c_u_x4036_ 1
     x1215 c_u_x4037_ 1
     x1215 c_u_x4041_ 1
     x1215 c_u_x4042_ 1
     x1215 c_u_x4047_ 1
     x1215 c_u_x4052_ 1
     x1216 c_e_x2559_ -1
     x1216 c_u_x2726_ -1
     x1216 c_u_x2750_ -1
     x1216 c_u_x2776_ -1
     x1216 c_u_x2778_ -1
     x1216 c_u_x4026_ 1
     x1216 c_u_x4034_ 1
     x1216 c_u_x4035_ 1
     x1216 c_u_x4036_ 1
     x1216 c_u_x4037_ 1
     x1216 c_u_x4038_ 1
     x1216 c_u_x4042_ 1
     x1217 c_e_x2559_ -1
     x1217 c_u_x2728_ -1
     x1217 c_u_x2756_ -1
     x1217 c_u_x2763_ -1
     x1217 c_u_x2769_ -1
     x1217 c_u_x2776_ -1
     x1217 c_u_x4027_ 1
     x1217 c_u_x4032_ 1
     x1217 c_u_x4034_ 1
     x1217 c_u_x4035_ 1
     x1217 c_u_x4036_ 1
     x1217 c_u_x4037_ 1
     x1217 c_u_x4038_ 1
     x1217 c_u_x4039_ 1
     x1217 c_u_x4043_ 1
     x1217 c_u_x4048_ 1
     x1218 c_e_x2559_ -1
     x1218 c_u_x2734_ -1
     x1218 c_u_x2742_ -1
     x1218 c_u_x4028_ 1
     x1218 c_u_x4034_ 1
     x1218 c_u_x4035_ 1
     x1218 c_u_x4036_ 1
     x1218 c_u_x4037_ 1
     x1218 c_u_x4038_ 1
     x1218 c_u_x4039_ 1
     x1218 c_u_x4040_ 1
     x1218 c_u_x4041_ 1
     x1218 c_u_x4042_ 1
     x1218 c_u_x4046_ 1
     x1218 c_u_x4047_ 1
     x1218 c_u_x4052_ 1
     x1219 c_e_x2559_ -1
     x1219 c_u_x2736_ -1
     x1219 c_u_x2750_ -1
     x1219 c_u_x2760_ -1
     x1219 c_u_x2778_ -1
     x1219 c_u_x4029_ 1
     x1219 c_u_x4033_ 1
     x1219 c_u_x4034_ 1
     x1219 c_u_x4035_ 1
     x1219 c_u_x4036_ 1
     x1219 c_u_x4037_ 1
     x1219 c_u_x4038_ 1
     x1219 c_u_x4039_ 1
     x1219 c_u_x4040_ 1
     x1219 c_u_x4041_ 1
     x1219 c_u_x4042_ 1
     x1219 c_u_x4043_ 1
     x1219 c_u_x4047_ 1
     x1220 c_e_x2561_ -1
     x1220 c_u_x2668_ -1
     x1220 c_u_x4034_ 1
     x1221 c_e_x2561_ -1
     x1221 c_u_x2670_ -1
     x1221 c_u_x4035_ 1
     x1222 c_e_x2561_ -1
     x1222 c_u_x2672_ -1
     x1222 c_u_x4036_ 1
     x1223 x2434 0.0035933905669738851
     x1223 c_e_x2561_ -1
     x1223 c_u_x2744_ -1
     x1223 c_u_x4037_ 1
     x1223 c_u_x4056_ 1
     x1224 c_e_x2561_ -1
     x1224 c_u_x2684_ -1
     x1224 c_u_x4038_ 1
     x1225 c_e_x2561_ -1
     x1225 c_u_x2686_ -1
     x1225 c_u_x2746_ -1
     x1225 c_u_x2752_ -1
     x1225 c_u_x4039_ 1
     x1226 c_e_x2561_ -1
     x1226 c_u_x2688_ -1
     x1226 c_u_x2767_ -1
     x1226 c_u_x4040_ 1
     x1227 c_e_x2561_ -1
     x1227 c_u_x2690_ -1
     x1227 c_u_x2767_ -1
     x1227 c_u_x4041_ 1
     x1228 c_e_x2561_ -1
     x1228 c_u_x2692_ -1
     x1228 c_u_x2744_ -1
     x1228 c_u_x4042_ 1
     x1229 c_e_x2561_ -1
     x1229 c_u_x2704_ -1
     x1229 c_u_x2740_ -1
     x1229 c_u_x4043_ 1
     x1230 c_e_x2561_ -1
     x1230 c_u_x2706_ -1
     x1230 c_u_x2746_ -1
     x1230 c_u_x2752_ -1
     x1230 c_u_x4044_ 1
     x1231 c_e_x2561_ -1
     x1231 c_u_x2708_ -1
     x1231 c_u_x4045_ 1
     x1232 c_e_x2561_ -1
     x1232 c_u_x2710_ -1
     x1232 c_u_x2756_ -1
     x1232 c_u_x4046_ 1
     x1233 c_e_x2561_ -1
     x1233 c_u_x2712_ -1
     x1233 c_u_x4047_ 1
     x1234 c_e_x2561_ -1
     x1234 c_u_x2722_ -1
     x1234 c_u_x2738_ -1
     x1234 c_u_x2740_ -1
     x1234 c_u_x2748_ -1
     x1234 c_u_x2765_ -1
     x1234 c_u_x4048_ 1
     x1235 c_e_x2561_ -1
     x1235 c_u_x2724_ -1
     x1235 c_u_x2742_ -1
     x1235 c_u_x2748_ -1
     x1235 c_u_x2765_ -1
     x1235 c_u_x4049_ 1
     x1236 c_e_x2561_ -1
     x1236 c_u_x2726_ -1
     x1236 c_u_x2776_ -1
     x1236 c_u_x2778_ -1
     x1236 c_u_x4050_ 1
     x1237 c_e_x2561_ -1
     x1237 c_u_x2728_ -1
     x1237 c_u_x2756_ -1
     x1237 c_u_x2763_ -1
     x1237 c_u_x2769_ -1
     x1237 c_u_x2776_ -1
     x1237 c_u_x4051_ 1
     x1238 x2434 0.0092766610034430413
     x1238 c_e_x2561_ -1
     x1238 c_u_x2763_ -1
     x1238 c_u_x4052_ 1
     x1238 c_u_x4057_ 1
     x1239 c_e_x2561_ -1
     x1239 c_u_x2734_ -1
     x1239 c_u_x2742_ -1
     x1239 c_u_x4053_ 1
     x1240 c_e_x2561_ -1
     x1240 c_u_x2736_ -1
     x1240 c_u_x2750_ -1
     x1240 c_u_x2760_ -1
     x1240 c_u_x2778_ -1
     x1240 c_u_x4054_ 1
     x1241 x2434 0.017801566658146778
     x1241 c_e_x2561_ -1
     x1241 c_u_x2760_ -1
     x1241 c_u_x2769_ -1
     x1241 c_u_x4055_ 1
     x1241 c_u_x4058_ 1
     x1242 x2434 -0.11149353748483357
     x1242 c_e_x2435_ 1
     x1242 c_u_x2448_ -1
     x1242 c_u_x2450_ -1
     x1242 c_u_x2452_ -1
     x1242 c_u_x2454_ -1
     x1242 c_u_x2456_ -1
     x1242 c_u_x2458_ -1
     x1242 c_u_x2460_ -1
     x1242 c_u_x2462_ -1
     x1242 c_u_x2464_ -1
     x1242 c_u_x2466_ -1
     x1242 c_u_x2468_ -1
     x1242 c_u_x2470_ -1
     x1242 c_u_x2472_ -1
     x1242 c_u_x2474_ -1
     x1242 c_u_x2476_ -1
     x1242 c_u_x2478_ -1
     x1242 c_u_x2578_ -1
     x1242 c_u_x2580_ -1
     x1242 c_u_x2582_ -1
     x1242 c_u_x2599_ -1
     x1242 c_u_x2601_ -1
     x1242 c_u_x2603_ -1
     x1242 c_u_x2620_ -1
     x1242 c_u_x2622_ -1
     x1243 x2434 -0.083784070859080129
     x1243 c_e_x2435_ 1
     x1243 c_u_x2448_ -1
     x1243 c_u_x2450_ -1
     x1243 c_u_x2452_ -1
     x1243 c_u_x2454_ -1
     x1243 c_u_x2456_ -1
     x1243 c_u_x2458_ -1
     x1243 c_u_x2460_ -1
     x1243 c_u_x2462_ -1
     x1243 c_u_x2480_ -1
     x1244 x2434 -0.068705838837603228
     x1244 c_e_x2435_ 1
     x1244 c_u_x2482_ -1
     x1244 c_u_x2484_ -1
     x1244 c_u_x2486_ -1
     x1244 c_u_x2488_ -1
     x1244 c_u_x2490_ -1
     x1244 c_u_x2492_ -1
     x1244 c_u_x2624_ -1
     x1244 c_u_x2626_ -1
     x1244 c_u_x2628_ -1
     x1244 c_u_x2630_ -1
     x1244 c_u_x2632_ -1
     x1244 c_u_x2641_ -1
     x1244 c_u_x2643_ -1
     x1244 c_u_x2645_ -1
     x1244 c_u_x2647_ -1
     x1245 x2434 -0.068705838837603228
     x1245 c_e_x2435_ 1
     x1245 c_u_x2482_ -1
     x1245 c_u_x2494_ -1
     x1245 c_u_x2496_ -1
     x1245 c_u_x2498_ -1
     x1245 c_u_x2500_ -1
     x1245 c_u_x2502_ -1
     x1245 c_u_x2632_ -1
     x1246 x2434 -0.054679525316220494
     x1246 c_e_x2436_ 1
     x1246 c_u_x2510_ -1
     x1246 c_u_x2512_ -1
     x1246 c_u_x2514_ -1
     x1246 c_u_x2516_ -1
     x1246 c_u_x2518_ -1
     x1246 c_u_x2520_ -1
     x1246 c_u_x2522_ -1
     x1246 c_u_x2632_ -1
     x1247 x2434 -0.067310759920496982
     x1247 c_e_x2436_ 1
     x1247 c_u_x2510_ -1
     x1247 c_u_x2512_ -1
     x1247 c_u_x2514_ -1
     x1247 c_u_x2516_ -1
     x1247 c_u_x2518_ -1
     x1247 c_u_x2524_ -1
     x1247 c_u_x2526_ -1
     x1247 c_u_x2528_ -1
     x1247 c_u_x2530_ -1
     x1247 c_u_x2532_ -1
     x1247 c_u_x2624_ -1
     x1247 c_u_x2626_ -1
     x1247 c_u_x2628_ -1
     x1247 c_u_x2630_ -1
     x1247 c_u_x2632_ -1
     x1247 c_u_x2641_ -1
     x1247 c_u_x2643_ -1
     x1247 c_u_x2645_ -1
     x1247 c_u_x2647_ -1
     x1248 x2434 -0.067310759920496982
     x1248 c_e_x2436_ 1
     x1248 c_u_x2534_ -1
     x1248 c_u_x2536_ -1
     x1248 c_u_x2538_ -1
     x1248 c_u_x2540_ -1
     x1248 c_u_x2542_ -1
     x1248 c_u_x2544_ -1
     x1248 c_u_x2546_ -1
     x1248 c_u_x2548_ -1
     x1248 c_u_x2550_ -1
     x1248 c_u_x2552_ -1
     x1248 c_u_x2649_ -1
     x1248 c_u_x2655_ -1
     x1248 c_u_x2657_ -1
     x1248 c_u_x2659_ -1
     x1248 c_u_x2661_ -1
     x1248 c_u_x2663_ -1
     x1248 c_u_x2665_ -1
     x1248 c_u_x2667_ -1
     x1248 c_u_x2669_ -1
     x1248 c_u_x2673_ -1
     x1248 c_u_x2675_ -1
     x1248 c_u_x2677_ -1
     x1248 c_u_x2679_ -1
     x1248 c_u_x2681_ -1
     x1248 c_u_x2683_ -1
     x1248 c_u_x2685_ -1
     x1248 c_u_x2687_ -1
     x1248 c_u_x2693_ -1
     x1248 c_u_x2695_ -1
     x1248 c_u_x2697_ -1
     x1248 c_u_x2699_ -1
     x1248 c_u_x2701_ -1
     x1248 c_u_x2703_ -1
     x1248 c_u_x2705_ -1
     x1248 c_u_x2713_ -1
     x1248 c_u_x2715_ -1
     x1248 c_u_x2717_ -1
     x1248 c_u_x2719_ -1
     x1248 c_u_x2721_ -1
     x1248 c_u_x2729_ -1
     x1248 c_u_x2731_ -1
     x1248 c_u_x2737_ -1
     x1248 c_u_x2739_ -1
     x1248 c_u_x2745_ -1
     x1248 c_u_x2747_ -1
     x1248 c_u_x2751_ -1
     x1248 c_u_x2753_ -1
     x1248 c_u_x2757_ -1
     x1248 c_u_x2764_ -1
     x1248 c_u_x2766_ -1
     x1248 c_u_x2771_ -1
     x1248 c_u_x2773_ -1
     x1249 x2434 -0.067310759920496982
     x1249 c_e_x2436_ 1
     x1249 c_u_x2534_ -1
     x1249 c_u_x2536_ -1
     x1249 c_u_x2538_ -1
     x1249 c_u_x2540_ -1
     x1249 c_u_x2542_ -1
     x1249 c_u_x2554_ -1
     x1249 c_u_x2556_ -1
     x1249 c_u_x2558_ -1
     x1249 c_u_x2560_ -1
     x1249 c_u_x2562_ -1
     x1249 c_u_x2649_ -1
     x1249 c_u_x2655_ -1
     x1249 c_u_x2659_ -1
     x1249 c_u_x2661_ -1
     x1249 c_u_x2663_ -1
     x1249 c_u_x2665_ -1
     x1249 c_u_x2667_ -1
     x1249 c_u_x2669_ -1
     x1249 c_u_x2671_ -1
     x1249 c_u_x2677_ -1
     x1249 c_u_x2679_ -1
     x1249 c_u_x2681_ -1
     x1249 c_u_x2683_ -1
     x1249 c_u_x2685_ -1
     x1249 c_u_x2687_ -1
     x1249 c_u_x2689_ -1
     x1249 c_u_x2691_ -1
     x1249 c_u_x2699_ -1
     x1249 c_u_x2701_ -1
     x1249 c_u_x2703_ -1
     x1249 c_u_x2705_ -1
     x1249 c_u_x2707_ -1
     x1249 c_u_x2709_ -1
     x1249 c_u_x2711_ -1
     x1249 c_u_x2719_ -1
     x1249 c_u_x2721_ -1
     x1249 c_u_x2723_ -1
     x1249 c_u_x2725_ -1
     x1249 c_u_x2727_ -1
     x1249 c_u_x2733_ -1
     x1249 c_u_x2735_ -1
     x1249 c_u_x2737_ -1
     x1249 c_u_x2739_ -1
     x1249 c_u_x2741_ -1
     x1249 c_u_x2743_ -1
     x1249 c_u_x2745_ -1
     x1249 c_u_x2747_ -1
     x1249 c_u_x2749_ -1
     x1249 c_u_x2751_ -1
     x1249 c_u_x2755_ -1
     x1249 c_u_x2759_ -1
     x1249 c_u_x2762_ -1
     x1249 c_u_x2764_ -1
     x1249 c_u_x2766_ -1
     x1249 c_u_x2768_ -1
     x1249 c_u_x2773_ -1
     x1249 c_u_x2775_ -1
     x1249 c_u_x2777_ -1
     x1250 c_e_x2437_ 1
     x1251 c_e_x2438_ 1
     x1252 c_e_x2439_ 1
     x1253 c_e_x2440_ 1
     x1254 c_e_x2441_ 1
     x1255 c_e_x2442_ 1
     x1255 c_u_x2831_ -1
     x1255 c_u_x2832_ -1
     x1256 c_e_x2443_ 1
     x1256 c_u_x2843_ -1
     x1257 c_e_x2444_ 1
     x1258 c_e_x2445_ 1
     x1258 c_u_x2866_ -1
     x1258 c_u_x2867_ -1
     x1259 c_e_x2446_ 1
     x1259 c_u_x2878_ -1
     x1260 c_e_x2447_ 1
     x1260 c_u_x2448_ 1
     x1261 c_e_x2449_ 1
     x1261 c_u_x2450_ 1
     x1261 c_u_x2901_ -1
     x1261 c_u_x2902_ -1
     x1262 c_e_x2451_ 1
     x1262 c_u_x2452_ 1
     x1262 c_u_x2913_ -1
     x1263 c_e_x2453_ 1
     x1263 c_u_x2454_ 1
     x1264 c_e_x2455_ 1
     x1264 c_u_x2456_ 1
     x1264 c_u_x2936_ -1
     x1264 c_u_x2937_ -1
     x1265 c_e_x2457_ 1
     x1265 c_u_x2458_ 1
     x1265 c_u_x2948_ -1
     x1266 c_e_x2459_ 1
     x1266 c_u_x2460_ 1
     x1267 c_e_x2461_ 1
     x1267 c_u_x2462_ 1
     x1267 c_u_x2971_ -1
     x1267 c_u_x2972_ -1
     x1268 c_e_x2463_ 1
     x1268 c_u_x2464_ 1
     x1268 c_u_x2983_ -1
     x1269 c_e_x2465_ 1
     x1269 c_u_x2466_ 1
     x1270 c_e_x2467_ 1
     x1270 c_u_x2468_ 1
     x1270 c_u_x3006_ -1
     x1270 c_u_x3007_ -1
     x1271 c_e_x2469_ 1
     x1271 c_u_x2470_ 1
     x1271 c_u_x3018_ -1
     x1272 c_e_x2471_ 1
     x1272 c_u_x2472_ 1
     x1273 c_e_x2473_ 1
     x1273 c_u_x2474_ 1
     x1274 c_e_x2475_ 1
     x1274 c_u_x2476_ 1
     x1275 c_e_x2477_ 1
     x1275 c_u_x2478_ 1
     x1276 c_e_x2479_ 1
     x1276 c_u_x2480_ 1
     x1277 c_e_x2481_ 1
     x1277 c_u_x2482_ 1
     x1278 c_e_x2483_ 1
     x1278 c_u_x2484_ 1
     x1279 c_e_x2485_ 1
     x1279 c_u_x2486_ 1
     x1279 c_u_x3126_ -1
     x1279 c_u_x3127_ -1
     x1279 c_u_x3128_ -1
     x1279 c_u_x3129_ -1
     x1280 c_e_x2487_ 1
     x1280 c_u_x2488_ 1
     x1280 c_u_x3152_ -1
     x1280 c_u_x3153_ -1
     x1280 c_u_x3154_ -1
     x1281 c_e_x2489_ 1
     x1281 c_u_x2490_ 1
     x1281 c_u_x3179_ -1
     x1281 c_u_x3180_ -1
     x1281 c_u_x3181_ -1
     x1281 c_u_x3182_ -1
     x1282 c_e_x2491_ 1
     x1282 c_u_x2492_ 1
     x1283 c_e_x2493_ 1
     x1283 c_u_x2494_ 1
     x1284 c_e_x2495_ 1
     x1284 c_u_x2496_ 1
     x1284 c_u_x3240_ -1
     x1285 c_e_x2497_ 1
     x1285 c_u_x2498_ 1
     x1285 c_u_x3264_ -1
     x1285 c_u_x3265_ -1
     x1285 c_u_x3266_ -1
     x1285 c_u_x3267_ -1
     x1286 c_e_x2499_ 1
     x1286 c_u_x2500_ 1
     x1286 c_u_x3290_ -1
     x1286 c_u_x3291_ -1
     x1286 c_u_x3292_ -1
     x1287 c_e_x2501_ 1
     x1287 c_u_x2502_ 1
     x1288 c_e_x2503_ 1
     x1289 c_e_x2504_ 1
     x1289 c_u_x3331_ -1
     x1290 c_e_x2505_ 1
     x1290 c_u_x3351_ -1
     x1290 c_u_x3352_ -1
     x1290 c_u_x3353_ -1
     x1291 c_e_x2506_ 1
     x1291 c_u_x3376_ -1
     x1291 c_u_x3377_ -1
     x1291 c_u_x3378_ -1
     x1291 c_u_x3379_ -1
     x1292 c_e_x2507_ 1
     x1292 c_u_x3401_ -1
     x1292 c_u_x3402_ -1
     x1293 c_e_x2508_ 1
     x1293 c_u_x3424_ -1
     x1293 c_u_x3425_ -1
     x1293 c_u_x3426_ -1
     x1293 c_u_x3679_ -1
     x1293 c_u_x3680_ -1
     x1293 c_u_x3681_ -1
     x1293 c_u_x3682_ -1
     x1294 c_e_x2509_ 1
     x1294 c_u_x2510_ 1
     x1294 c_u_x3449_ -1
     x1295 c_e_x2511_ 1
     x1295 c_u_x2512_ 1
     x1295 c_u_x3471_ -1
     x1295 c_u_x3472_ -1
     x1295 c_u_x3473_ -1
     x1295 c_u_x3474_ -1
     x1296 c_e_x2513_ 1
     x1296 c_u_x2514_ 1
     x1296 c_u_x3495_ -1
     x1296 c_u_x3496_ -1
     x1297 c_e_x2515_ 1
     x1297 c_u_x2516_ 1
     x1297 c_u_x3515_ -1
     x1298 c_e_x2517_ 1
     x1298 c_u_x2518_ 1
     x1298 c_u_x3561_ -1
     x1298 c_u_x3562_ -1
     x1298 c_u_x3563_ -1
     x1299 c_e_x2519_ 1
     x1299 c_u_x2520_ 1
     x1300 c_e_x2521_ 1
     x1300 c_u_x2522_ 1
     x1301 c_e_x2523_ 1
     x1301 c_u_x2524_ 1
     x1301 c_u_x3583_ -1
     x1302 c_e_x2525_ 1
     x1302 c_u_x2526_ 1
     x1302 c_u_x3604_ -1
     x1302 c_u_x3605_ -1
     x1302 c_u_x3606_ -1
     x1302 c_u_x3607_ -1
     x1303 c_e_x2527_ 1
     x1303 c_u_x2528_ 1
     x1303 c_u_x3630_ -1
     x1303 c_u_x3631_ -1
     x1304 c_e_x2529_ 1
     x1304 c_u_x2530_ 1
     x1304 c_u_x3654_ -1
     x1304 c_u_x3655_ -1
     x1305 c_e_x2531_ 1
     x1305 c_u_x2532_ 1
     x1306 c_e_x2533_ 1
     x1306 c_u_x2534_ 1
     x1306 c_u_x3707_ -1
     x1306 c_u_x3708_ -1
     x1307 c_e_x2535_ 1
     x1307 c_u_x2536_ 1
     x1307 c_u_x3731_ -1
     x1307 c_u_x3732_ -1
     x1308 c_e_x2537_ 1
     x1308 c_u_x2538_ 1
     x1308 c_u_x3757_ -1
     x1308 c_u_x3758_ -1
     x1308 c_u_x3759_ -1
     x1308 c_u_x3760_ -1
     x1308 c_u_x3761_ -1
     x1308 c_u_x3762_ -1
     x1309 c_e_x2539_ 1
     x1309 c_u_x2540_ 1
     x1309 c_u_x3787_ -1
     x1309 c_u_x3788_ -1
     x1309 c_u_x3789_ -1
     x1309 c_u_x3790_ -1
     x1310 c_e_x2541_ 1
     x1310 c_u_x2542_ 1
     x1310 c_u_x3815_ -1
     x1310 c_u_x3816_ -1
     x1310 c_u_x3817_ -1
     x1310 c_u_x3949_ -1
     x1310 c_u_x3950_ -1
     x1310 c_u_x3951_ -1
     x1311 c_e_x2543_ 1
     x1311 c_u_x2544_ 1
     x1311 c_u_x3842_ -1
     x1311 c_u_x3843_ -1
     x1311 c_u_x3844_ -1
     x1311 c_u_x3845_ -1
     x1312 c_e_x2545_ 1
     x1312 c_u_x2546_ 1
     x1312 c_u_x3869_ -1
     x1312 c_u_x3870_ -1
     x1312 c_u_x3871_ -1
     x1313 c_e_x2547_ 1
     x1313 c_u_x2548_ 1
     x1313 c_u_x3896_ -1
     x1313 c_u_x3897_ -1
     x1313 c_u_x3898_ -1
     x1313 c_u_x3899_ -1
     x1314 c_e_x2549_ 1
     x1314 c_u_x2550_ 1
     x1314 c_u_x3922_ -1
     x1314 c_u_x3923_ -1
     x1314 c_u_x3924_ -1
     x1315 c_e_x2551_ 1
     x1315 c_u_x2552_ 1
     x1316 c_e_x2553_ 1
     x1316 c_u_x2554_ 1
     x1316 c_u_x3976_ -1
     x1316 c_u_x3977_ -1
     x1316 c_u_x3978_ -1
     x1316 c_u_x3979_ -1
     x1317 c_e_x2555_ 1
     x1317 c_u_x2556_ 1
     x1317 c_u_x4003_ -1
     x1317 c_u_x4004_ -1
     x1317 c_u_x4005_ -1
     x1318 c_e_x2557_ 1
     x1318 c_u_x2558_ 1
     x1318 c_u_x4030_ -1
     x1318 c_u_x4031_ -1
     x1318 c_u_x4032_ -1
     x1318 c_u_x4033_ -1
     x1319 c_e_x2559_ 1
     x1319 c_u_x2560_ 1
     x1319 c_u_x4056_ -1
     x1319 c_u_x4057_ -1
     x1319 c_u_x4058_ -1
     x1320 c_e_x2561_ 1
     x1320 c_u_x2562_ 1
     x1321 x2434 0.00015035106974786128
     x1321 c_u_x2563_ 1
     x1322 x2434 3.007021394957225e-05
     x1322 c_u_x2563_ 1
     x1323 x2434 6.0140427899144479e-06
     x1323 c_u_x2563_ 1
     x1324 x2434 1.2028085579828894e-06
     x1324 c_u_x2563_ 1
     x1325 x2434 2.4056171159657784e-07
     x1325 c_u_x2563_ 1
     x1326 x2434 0.00015035106974786128
     x1326 c_u_x2564_ 1
     x1327 x2434 3.007021394957225e-05
     x1327 c_u_x2564_ 1
     x1328 x2434 6.0140427899144479e-06
     x1328 c_u_x2564_ 1
     x1329 x2434 1.2028085579828894e-06
     x1329 c_u_x2564_ 1
     x1330 x2434 2.4056171159657784e-07
     x1330 c_u_x2564_ 1
     x1331 x2434 4.8112342319315557e-08
     x1331 c_u_x2564_ 1
     x1332 x2434 0.00015035106974786128
     x1332 c_u_x2565_ 1
     x1333 x2434 3.007021394957225e-05
     x1333 c_u_x2565_ 1
     x1334 x2434 6.0140427899144479e-06
     x1334 c_u_x2565_ 1
     x1335 x2434 1.2028085579828894e-06
     x1335 c_u_x2565_ 1
     x1336 x2434 2.4056171159657784e-07
     x1336 c_u_x2565_ 1
     x1337 x2434 4.8112342319315557e-08
     x1337 c_u_x2565_ 1
     x1338 x2434 9.62246846386311e-09
     x1338 c_u_x2565_ 1
     x1339 x2434 1.9244936927726217e-09
     x1339 c_u_x2565_ 1
     x1340 x2434 3.8489873855452417e-10
     x1340 c_u_x2565_ 1
     x1341 x2434 7.6979747710904821e-11
     x1341 c_u_x2565_ 1
     x1342 x2434 1.5395949542180962e-11
     x1342 c_u_x2565_ 1
     x1343 x2434 3.0791899084361912e-12
     x1343 c_u_x2565_ 1
     x1344 x2434 0.00075175534873930653
     x1344 c_u_x2566_ 1
     x1345 x2434 0.00015035106974786128
     x1345 c_u_x2566_ 1
     x1346 x2434 3.0070213949572246e-05
     x1346 c_u_x2566_ 1
     x1347 x2434 6.0140427899144488e-06
     x1347 c_u_x2566_ 1
     x1348 x2434 1.2028085579828894e-06
     x1348 c_u_x2566_ 1
     x1349 x2434 2.4056171159657784e-07
     x1349 c_u_x2566_ 1
     x1350 x2434 4.8112342319315557e-08
     x1350 c_u_x2566_ 1
     x1351 x2434 9.6224684638631083e-09
     x1351 c_u_x2566_ 1
     x1352 x2434 1.9244936927726213e-09
     x1352 c_u_x2566_ 1
     x1353 x2434 3.8489873855452417e-10
     x1353 c_u_x2566_ 1
     x1354 x2434 7.6979747710904821e-11
     x1354 c_u_x2566_ 1
     x1355 x2434 1.5395949542180958e-11
     x1355 c_u_x2566_ 1
     x1356 x2434 3.0791899084361916e-12
     x1356 c_u_x2566_ 1
     x1357 x2434 6.1583798168723813e-13
     x1357 c_u_x2566_ 1
     x1358 x2434 1.2316759633744758e-13
     x1358 c_u_x2566_ 1
     x1359 x2434 2.4633519267489517e-14
     x1359 c_u_x2566_ 1
     x1360 x2434 4.9267038534979018e-15
     x1360 c_u_x2566_ 1
     x1361 x2434 9.853407706995802e-16
     x1361 c_u_x2566_ 1
     x1362 x2434 0.00075175534873930653
     x1362 c_u_x2567_ 1
     x1363 x2434 0.00015035106974786128
     x1363 c_u_x2567_ 1
     x1364 x2434 3.0070213949572246e-05
     x1364 c_u_x2567_ 1
     x1365 x2434 6.0140427899144488e-06
     x1365 c_u_x2567_ 1
     x1366 x2434 1.2028085579828894e-06
     x1366 c_u_x2567_ 1
     x1367 x2434 2.4056171159657784e-07
     x1367 c_u_x2567_ 1
     x1368 x2434 4.8112342319315557e-08
     x1368 c_u_x2567_ 1
     x1369 x2434 9.6224684638631083e-09
     x1369 c_u_x2567_ 1
     x1370 x2434 1.9244936927726213e-09
     x1370 c_u_x2567_ 1
     x1371 x2434 3.8489873855452417e-10
     x1371 c_u_x2567_ 1
     x1372 x2434 7.6979747710904821e-11
     x1372 c_u_x2567_ 1
     x1373 x2434 1.5395949542180958e-11
     x1373 c_u_x2567_ 1
     x1374 x2434 3.0791899084361916e-12
     x1374 c_u_x2567_ 1
     x1375 x2434 6.1583798168723813e-13
     x1375 c_u_x2567_ 1
     x1376 x2434 1.2316759633744758e-13
     x1376 c_u_x2567_ 1
     x1377 x2434 2.4633519267489517e-14
     x1377 c_u_x2567_ 1
     x1378 x2434 4.9267038534979018e-15
     x1378 c_u_x2567_ 1
     x1379 x2434 9.853407706995802e-16
     x1379 c_u_x2567_ 1
     x1380 x2434 1.9706815413991598e-16
     x1380 c_u_x2567_ 1
     x1381 x2434 0.00075175534873930653
     x1381 c_u_x2568_ 1
     x1382 x2434 0.00015035106974786128
     x1382 c_u_x2568_ 1
     x1383 x2434 3.0070213949572246e-05
     x1383 c_u_x2568_ 1
     x1384 x2434 6.0140427899144488e-06
     x1384 c_u_x2568_ 1
     x1385 x2434 1.2028085579828894e-06
     x1385 c_u_x2568_ 1
     x1386 x2434 2.4056171159657784e-07
     x1386 c_u_x2568_ 1
     x1387 x2434 4.8112342319315557e-08
     x1387 c_u_x2568_ 1
     x1388 x2434 9.6224684638631083e-09
     x1388 c_u_x2568_ 1
     x1389 x2434 1.9244936927726213e-09
     x1389 c_u_x2568_ 1
     x1390 x2434 3.8489873855452417e-10
     x1390 c_u_x2568_ 1
     x1391 x2434 7.6979747710904821e-11
     x1391 c_u_x2568_ 1
     x1392 x2434 1.5395949542180958e-11
     x1392 c_u_x2568_ 1
     x1393 x2434 3.0791899084361916e-12
     x1393 c_u_x2568_ 1
     x1394 x2434 6.1583798168723813e-13
     x1394 c_u_x2568_ 1
     x1395 x2434 1.2316759633744758e-13
     x1395 c_u_x2568_ 1
     x1396 x2434 2.4633519267489517e-14
     x1396 c_u_x2568_ 1
     x1397 x2434 4.9267038534979018e-15
     x1397 c_u_x2568_ 1
     x1398 x2434 9.853407706995802e-16
     x1398 c_u_x2568_ 1
     x1399 x2434 0.00075175534873930653
     x1399 c_u_x2569_ 1
     x1400 x2434 0.00015035106974786128
     x1400 c_u_x2569_ 1
     x1401 x2434 3.0070213949572246e-05
     x1401 c_u_x2569_ 1
     x1402 x2434 6.0140427899144488e-06
     x1402 c_u_x2569_ 1
     x1403 x2434 1.2028085579828894e-06
     x1403 c_u_x2569_ 1
     x1404 x2434 2.4056171159657784e-07
     x1404 c_u_x2569_ 1
     x1405 x2434 4.8112342319315557e-08
     x1405 c_u_x2569_ 1
     x1406 x2434 9.6224684638631083e-09
     x1406 c_u_x2569_ 1
     x1407 x2434 1.9244936927726213e-09
     x1407 c_u_x2569_ 1
     x1408 x2434 3.8489873855452417e-10
     x1408 c_u_x2569_ 1
     x1409 x2434 7.6979747710904821e-11
     x1409 c_u_x2569_ 1
     x1410 x2434 1.5395949542180958e-11
     x1410 c_u_x2569_ 1
     x1411 x2434 3.0791899084361916e-12
     x1411 c_u_x2569_ 1
     x1412 x2434 6.1583798168723813e-13
     x1412 c_u_x2569_ 1
     x1413 x2434 1.2316759633744758e-13
     x1413 c_u_x2569_ 1
     x1414 x2434 2.4633519267489517e-14
     x1414 c_u_x2569_ 1
     x1415 x2434 0.00075175534873930653
     x1415 c_u_x2570_ 1
     x1416 x2434 0.00015035106974786128
     x1416 c_u_x2570_ 1
     x1417 x2434 3.0070213949572246e-05
     x1417 c_u_x2570_ 1
     x1418 x2434 6.0140427899144488e-06
     x1418 c_u_x2570_ 1
     x1419 x2434 1.2028085579828894e-06
     x1419 c_u_x2570_ 1
     x1420 x2434 2.4056171159657784e-07
     x1420 c_u_x2570_ 1
     x1421 x2434 4.8112342319315557e-08
     x1421 c_u_x2570_ 1
     x1422 x2434 9.6224684638631083e-09
     x1422 c_u_x2570_ 1
     x1423 x2434 1.9244936927726213e-09
     x1423 c_u_x2570_ 1
     x1424 x2434 3.8489873855452417e-10
     x1424 c_u_x2570_ 1
     x1425 x2434 7.6979747710904821e-11
     x1425 c_u_x2570_ 1
     x1426 x2434 1.5395949542180958e-11
     x1426 c_u_x2570_ 1
     x1427 x2434 3.0791899084361916e-12
     x1427 c_u_x2570_ 1
     x1428 x2434 6.1583798168723813e-13
     x1428 c_u_x2570_ 1
     x1429 x2434 1.2316759633744758e-13
     x1429 c_u_x2570_ 1
     x1430 x2434 2.4633519267489517e-14
     x1430 c_u_x2570_ 1
     x1431 x2434 0.00075175534873930653
     x1431 c_u_x2571_ 1
     x1432 x2434 0.00015035106974786128
     x1432 c_u_x2571_ 1
     x1433 x2434 3.0070213949572246e-05
     x1433 c_u_x2571_ 1
     x1434 x2434 6.0140427899144488e-06
     x1434 c_u_x2571_ 1
     x1435 x2434 1.2028085579828894e-06
     x1435 c_u_x2571_ 1
     x1436 x2434 2.4056171159657784e-07
     x1436 c_u_x2571_ 1
     x1437 x2434 4.8112342319315557e-08
     x1437 c_u_x2571_ 1
     x1438 x2434 9.6224684638631083e-09
     x1438 c_u_x2571_ 1
     x1439 x2434 1.9244936927726213e-09
     x1439 c_u_x2571_ 1
     x1440 x2434 3.8489873855452417e-10
     x1440 c_u_x2571_ 1
     x1441 x2434 7.6979747710904821e-11
     x1441 c_u_x2571_ 1
     x1442 x2434 1.5395949542180958e-11
     x1442 c_u_x2571_ 1
     x1443 x2434 3.0791899084361916e-12
     x1443 c_u_x2571_ 1
     x1444 x2434 6.1583798168723813e-13
     x1444 c_u_x2571_ 1
     x1445 x2434 1.2316759633744758e-13
     x1445 c_u_x2571_ 1
     x1446 x2434 2.4633519267489517e-14
     x1446 c_u_x2571_ 1
     x1447 x2434 4.9267038534979018e-15
     x1447 c_u_x2571_ 1
     x1448 x2434 9.853407706995802e-16
     x1448 c_u_x2571_ 1
     x1449 x2434 0.00075175534873930653
     x1449 c_u_x2572_ 1
     x1450 x2434 0.00015035106974786128
     x1450 c_u_x2572_ 1
     x1451 x2434 3.0070213949572246e-05
     x1451 c_u_x2572_ 1
     x1452 x2434 6.0140427899144488e-06
     x1452 c_u_x2572_ 1
     x1453 x2434 1.2028085579828894e-06
     x1453 c_u_x2572_ 1
     x1454 x2434 2.4056171159657784e-07
     x1454 c_u_x2572_ 1
     x1455 x2434 4.8112342319315557e-08
     x1455 c_u_x2572_ 1
     x1456 x2434 9.6224684638631083e-09
     x1456 c_u_x2572_ 1
     x1457 x2434 1.9244936927726213e-09
     x1457 c_u_x2572_ 1
     x1458 x2434 3.8489873855452417e-10
     x1458 c_u_x2572_ 1
     x1459 x2434 7.6979747710904821e-11
     x1459 c_u_x2572_ 1
     x1460 x2434 1.5395949542180958e-11
     x1460 c_u_x2572_ 1
     x1461 x2434 3.0791899084361916e-12
     x1461 c_u_x2572_ 1
     x1462 x2434 6.1583798168723813e-13
     x1462 c_u_x2572_ 1
     x1463 x2434 1.2316759633744758e-13
     x1463 c_u_x2572_ 1
     x1464 x2434 2.4633519267489517e-14
     x1464 c_u_x2572_ 1
     x1465 x2434 4.9267038534979018e-15
     x1465 c_u_x2572_ 1
     x1466 x2434 9.853407706995802e-16
     x1466 c_u_x2572_ 1
     x1467 x2434 0.00075175534873930653
     x1467 c_u_x2573_ 1
     x1468 x2434 0.00015035106974786128
     x1468 c_u_x2573_ 1
     x1469 x2434 3.0070213949572246e-05
     x1469 c_u_x2573_ 1
     x1470 x2434 6.0140427899144488e-06
     x1470 c_u_x2573_ 1
     x1471 x2434 1.2028085579828894e-06
     x1471 c_u_x2573_ 1
     x1472 x2434 2.4056171159657784e-07
     x1472 c_u_x2573_ 1
     x1473 x2434 4.8112342319315557e-08
     x1473 c_u_x2573_ 1
     x1474 x2434 9.6224684638631083e-09
     x1474 c_u_x2573_ 1
     x1475 x2434 1.9244936927726213e-09
     x1475 c_u_x2573_ 1
     x1476 x2434 3.8489873855452417e-10
     x1476 c_u_x2573_ 1
     x1477 x2434 7.6979747710904821e-11
     x1477 c_u_x2573_ 1
     x1478 x2434 1.5395949542180958e-11
     x1478 c_u_x2573_ 1
     x1479 x2434 3.0791899084361916e-12
     x1479 c_u_x2573_ 1
     x1480 x2434 6.1583798168723813e-13
     x1480 c_u_x2573_ 1
     x1481 x2434 0.00075175534873930653
     x1481 c_u_x2574_ 1
     x1482 x2434 0.00015035106974786128
     x1482 c_u_x2574_ 1
     x1483 x2434 3.0070213949572246e-05
     x1483 c_u_x2574_ 1
     x1484 x2434 6.0140427899144488e-06
     x1484 c_u_x2574_ 1
     x1485 x2434 1.2028085579828894e-06
     x1485 c_u_x2574_ 1
     x1486 x2434 2.4056171159657784e-07
     x1486 c_u_x2574_ 1
     x1487 x2434 4.8112342319315557e-08
     x1487 c_u_x2574_ 1
     x1488 x2434 9.6224684638631083e-09
     x1488 c_u_x2574_ 1
     x1489 x2434 1.9244936927726213e-09
     x1489 c_u_x2574_ 1
     x1490 x2434 3.8489873855452417e-10
     x1490 c_u_x2574_ 1
     x1491 x2434 7.6979747710904821e-11
     x1491 c_u_x2574_ 1
     x1492 x2434 1.5395949542180958e-11
     x1492 c_u_x2574_ 1
     x1493 x2434 3.0791899084361916e-12
     x1493 c_u_x2574_ 1
     x1494 x2434 0.00075175534873930653
     x1494 c_u_x2575_ 1
     x1495 x2434 0.00015035106974786128
     x1495 c_u_x2575_ 1
     x1496 x2434 3.0070213949572246e-05
     x1496 c_u_x2575_ 1
     x1497 x2434 6.0140427899144488e-06
     x1497 c_u_x2575_ 1
     x1498 x2434 1.2028085579828894e-06
     x1498 c_u_x2575_ 1
     x1499 x2434 2.4056171159657784e-07
     x1499 c_u_x2575_ 1
     x1500 x2434 4.8112342319315557e-08
     x1500 c_u_x2575_ 1
     x1501 x2434 9.6224684638631083e-09
     x1501 c_u_x2575_ 1
     x1502 x2434 1.9244936927726213e-09
     x1502 c_u_x2575_ 1
     x1503 x2434 3.8489873855452417e-10
     x1503 c_u_x2575_ 1
     x1504 x2434 7.6979747710904821e-11
     x1504 c_u_x2575_ 1
     x1505 x2434 1.5395949542180958e-11
     x1505 c_u_x2575_ 1
     x1506 x2434 0.00015035106974786128
     x1506 c_u_x2576_ 1
     x1507 x2434 3.007021394957225e-05
     x1507 c_u_x2576_ 1
     x1508 x2434 6.0140427899144479e-06
     x1508 c_u_x2576_ 1
     x1509 x2434 1.2028085579828894e-06
     x1509 c_u_x2576_ 1
     x1510 x2434 2.4056171159657784e-07
     x1510 c_u_x2576_ 1
     x1511 x2434 4.8112342319315557e-08
     x1511 c_u_x2576_ 1
     x1512 x2434 9.62246846386311e-09
     x1512 c_u_x2576_ 1
     x1513 x2434 1.9244936927726217e-09
     x1513 c_u_x2576_ 1
     x1514 x2434 3.8489873855452417e-10
     x1514 c_u_x2576_ 1
     x1515 x2434 7.6979747710904821e-11
     x1515 c_u_x2576_ 1
     x1516 x2434 1.5395949542180962e-11
     x1516 c_u_x2576_ 1
     x1517 x2434 0.00015035106974786128
     x1517 c_u_x2577_ 1
     x1518 x2434 3.007021394957225e-05
     x1518 c_u_x2577_ 1
     x1519 x2434 6.0140427899144479e-06
     x1519 c_u_x2577_ 1
     x1520 x2434 1.2028085579828894e-06
     x1520 c_u_x2577_ 1
     x1521 x2434 2.4056171159657784e-07
     x1521 c_u_x2577_ 1
     x1522 x2434 4.8112342319315557e-08
     x1522 c_u_x2577_ 1
     x1523 x2434 9.62246846386311e-09
     x1523 c_u_x2577_ 1
     x1524 x2434 1.9244936927726217e-09
     x1524 c_u_x2577_ 1
     x1525 x2434 3.8489873855452417e-10
     x1525 c_u_x2577_ 1
     x1526 x2434 0.00015035106974786128
     x1526 c_u_x2578_ 1
     x1526 c_u_x2579_ 1
     x1527 x2434 3.007021394957225e-05
     x1527 c_u_x2579_ 1
     x1528 x2434 6.0140427899144479e-06
     x1528 c_u_x2579_ 1
     x1529 x2434 1.2028085579828894e-06
     x1529 c_u_x2579_ 1
     x1530 x2434 2.4056171159657784e-07
     x1530 c_u_x2579_ 1
     x1531 x2434 4.8112342319315557e-08
     x1531 c_u_x2579_ 1
     x1532 x2434 9.62246846386311e-09
     x1532 c_u_x2579_ 1
     x1533 x2434 0.00015035106974786128
     x1533 c_u_x2580_ 1
     x1533 c_u_x2581_ 1
     x1534 x2434 3.007021394957225e-05
     x1534 c_u_x2581_ 1
     x1535 x2434 6.0140427899144479e-06
     x1535 c_u_x2581_ 1
     x1536 x2434 1.2028085579828894e-06
     x1536 c_u_x2581_ 1
     x1537 x2434 2.4056171159657784e-07
     x1537 c_u_x2581_ 1
     x1538 x2434 0.00075175534873930653
     x1538 c_u_x2582_ 1
     x1538 c_u_x2583_ 1
     x1539 x2434 0.00015035106974786128
     x1539 c_u_x2583_ 1
     x1540 x2434 3.0070213949572246e-05
     x1540 c_u_x2583_ 1
     x1541 x2434 6.0140427899144488e-06
     x1541 c_u_x2583_ 1
     x1542 x2434 0.00015035106974786128
     x1542 c_u_x2584_ 1
     x1543 x2434 3.007021394957225e-05
     x1543 c_u_x2584_ 1
     x1544 x2434 6.0140427899144479e-06
     x1544 c_u_x2584_ 1
     x1545 x2434 1.2028085579828894e-06
     x1545 c_u_x2584_ 1
     x1546 x2434 0.00015035106974786128
     x1546 c_u_x2585_ 1
     x1547 x2434 3.007021394957225e-05
     x1547 c_u_x2585_ 1
     x1548 x2434 6.0140427899144479e-06
     x1548 c_u_x2585_ 1
     x1549 x2434 1.2028085579828894e-06
     x1549 c_u_x2585_ 1
     x1550 x2434 2.4056171159657784e-07
     x1550 c_u_x2585_ 1
     x1551 x2434 4.8112342319315557e-08
     x1551 c_u_x2585_ 1
     x1552 x2434 9.62246846386311e-09
     x1552 c_u_x2585_ 1
     x1553 x2434 1.9244936927726217e-09
     x1553 c_u_x2585_ 1
     x1554 x2434 0.00015035106974786128
     x1554 c_u_x2586_ 1
     x1555 x2434 3.007021394957225e-05
     x1555 c_u_x2586_ 1
     x1556 x2434 6.0140427899144479e-06
     x1556 c_u_x2586_ 1
     x1557 x2434 1.2028085579828894e-06
     x1557 c_u_x2586_ 1
     x1558 x2434 2.4056171159657784e-07
     x1558 c_u_x2586_ 1
     x1559 x2434 4.8112342319315557e-08
     x1559 c_u_x2586_ 1
     x1560 x2434 9.62246846386311e-09
     x1560 c_u_x2586_ 1
     x1561 x2434 1.9244936927726217e-09
     x1561 c_u_x2586_ 1
     x1562 x2434 3.8489873855452417e-10
     x1562 c_u_x2586_ 1
     x1563 x2434 7.6979747710904821e-11
     x1563 c_u_x2586_ 1
     x1564 x2434 1.5395949542180962e-11
     x1564 c_u_x2586_ 1
     x1565 x2434 3.0791899084361912e-12
     x1565 c_u_x2586_ 1
     x1566 x2434 6.1583798168723813e-13
     x1566 c_u_x2586_ 1
     x1567 x2434 0.00075175534873930653
     x1567 c_u_x2587_ 1
     x1568 x2434 0.00015035106974786128
     x1568 c_u_x2587_ 1
     x1569 x2434 3.0070213949572246e-05
     x1569 c_u_x2587_ 1
     x1570 x2434 6.0140427899144488e-06
     x1570 c_u_x2587_ 1
     x1571 x2434 1.2028085579828894e-06
     x1571 c_u_x2587_ 1
     x1572 x2434 2.4056171159657784e-07
     x1572 c_u_x2587_ 1
     x1573 x2434 4.8112342319315557e-08
     x1573 c_u_x2587_ 1
     x1574 x2434 9.6224684638631083e-09
     x1574 c_u_x2587_ 1
     x1575 x2434 1.9244936927726213e-09
     x1575 c_u_x2587_ 1
     x1576 x2434 3.8489873855452417e-10
     x1576 c_u_x2587_ 1
     x1577 x2434 7.6979747710904821e-11
     x1577 c_u_x2587_ 1
     x1578 x2434 1.5395949542180958e-11
     x1578 c_u_x2587_ 1
     x1579 x2434 3.0791899084361916e-12
     x1579 c_u_x2587_ 1
     x1580 x2434 6.1583798168723813e-13
     x1580 c_u_x2587_ 1
     x1581 x2434 1.2316759633744758e-13
     x1581 c_u_x2587_ 1
     x1582 x2434 2.4633519267489517e-14
     x1582 c_u_x2587_ 1
     x1583 x2434 4.9267038534979018e-15
     x1583 c_u_x2587_ 1
     x1584 x2434 0.00075175534873930653
     x1584 c_u_x2588_ 1
     x1585 x2434 0.00015035106974786128
     x1585 c_u_x2588_ 1
     x1586 x2434 3.0070213949572246e-05
     x1586 c_u_x2588_ 1
     x1587 x2434 6.0140427899144488e-06
     x1587 c_u_x2588_ 1
     x1588 x2434 1.2028085579828894e-06
     x1588 c_u_x2588_ 1
     x1589 x2434 2.4056171159657784e-07
     x1589 c_u_x2588_ 1
     x1590 x2434 4.8112342319315557e-08
     x1590 c_u_x2588_ 1
     x1591 x2434 9.6224684638631083e-09
     x1591 c_u_x2588_ 1
     x1592 x2434 1.9244936927726213e-09
     x1592 c_u_x2588_ 1
     x1593 x2434 3.8489873855452417e-10
     x1593 c_u_x2588_ 1
     x1594 x2434 7.6979747710904821e-11
     x1594 c_u_x2588_ 1
     x1595 x2434 1.5395949542180958e-11
     x1595 c_u_x2588_ 1
     x1596 x2434 3.0791899084361916e-12
     x1596 c_u_x2588_ 1
     x1597 x2434 6.1583798168723813e-13
     x1597 c_u_x2588_ 1
     x1598 x2434 1.2316759633744758e-13
     x1598 c_u_x2588_ 1
     x1599 x2434 2.4633519267489517e-14
     x1599 c_u_x2588_ 1
     x1600 x2434 4.9267038534979018e-15
     x1600 c_u_x2588_ 1
     x1601 x2434 9.853407706995802e-16
     x1601 c_u_x2588_ 1
     x1602 x2434 1.9706815413991598e-16
     x1602 c_u_x2588_ 1
     x1603 x2434 0.00075175534873930653
     x1603 c_u_x2589_ 1
     x1604 x2434 0.00015035106974786128
     x1604 c_u_x2589_ 1
     x1605 x2434 3.0070213949572246e-05
     x1605 c_u_x2589_ 1
     x1606 x2434 6.0140427899144488e-06
     x1606 c_u_x2589_ 1
     x1607 x2434 1.2028085579828894e-06
     x1607 c_u_x2589_ 1
     x1608 x2434 2.4056171159657784e-07
     x1608 c_u_x2589_ 1
     x1609 x2434 4.8112342319315557e-08
     x1609 c_u_x2589_ 1
     x1610 x2434 9.6224684638631083e-09
     x1610 c_u_x2589_ 1
     x1611 x2434 1.9244936927726213e-09
     x1611 c_u_x2589_ 1
     x1612 x2434 3.8489873855452417e-10
     x1612 c_u_x2589_ 1
     x1613 x2434 7.6979747710904821e-11
     x1613 c_u_x2589_ 1
     x1614 x2434 1.5395949542180958e-11
     x1614 c_u_x2589_ 1
     x1615 x2434 3.0791899084361916e-12
     x1615 c_u_x2589_ 1
     x1616 x2434 6.1583798168723813e-13
     x1616 c_u_x2589_ 1
     x1617 x2434 1.2316759633744758e-13
     x1617 c_u_x2589_ 1
     x1618 x2434 2.4633519267489517e-14
     x1618 c_u_x2589_ 1
     x1619 x2434 4.9267038534979018e-15
     x1619 c_u_x2589_ 1
     x1620 x2434 9.853407706995802e-16
     x1620 c_u_x2589_ 1
     x1621 x2434 1.9706815413991598e-16
     x1621 c_u_x2589_ 1
     x1622 x2434 0.00075175534873930653
     x1622 c_u_x2590_ 1
     x1623 x2434 0.00015035106974786128
     x1623 c_u_x2590_ 1
     x1624 x2434 3.0070213949572246e-05
     x1624 c_u_x2590_ 1
     x1625 x2434 6.0140427899144488e-06
     x1625 c_u_x2590_ 1
     x1626 x2434 1.2028085579828894e-06
     x1626 c_u_x2590_ 1
     x1627 x2434 2.4056171159657784e-07
     x1627 c_u_x2590_ 1
     x1628 x2434 4.8112342319315557e-08
     x1628 c_u_x2590_ 1
     x1629 x2434 9.6224684638631083e-09
     x1629 c_u_x2590_ 1
     x1630 x2434 1.9244936927726213e-09
     x1630 c_u_x2590_ 1
     x1631 x2434 3.8489873855452417e-10
     x1631 c_u_x2590_ 1
     x1632 x2434 7.6979747710904821e-11
     x1632 c_u_x2590_ 1
     x1633 x2434 1.5395949542180958e-11
     x1633 c_u_x2590_ 1
     x1634 x2434 3.0791899084361916e-12
     x1634 c_u_x2590_ 1
     x1635 x2434 6.1583798168723813e-13
     x1635 c_u_x2590_ 1
     x1636 x2434 1.2316759633744758e-13
     x1636 c_u_x2590_ 1
     x1637 x2434 2.4633519267489517e-14
     x1637 c_u_x2590_ 1
     x1638 x2434 4.9267038534979018e-15
     x1638 c_u_x2590_ 1
     x1639 x2434 9.853407706995802e-16
     x1639 c_u_x2590_ 1
     x1640 x2434 0.00075175534873930653
     x1640 c_u_x2591_ 1
     x1641 x2434 0.00015035106974786128
     x1641 c_u_x2591_ 1
     x1642 x2434 3.0070213949572246e-05
     x1642 c_u_x2591_ 1
     x1643 x2434 6.0140427899144488e-06
     x1643 c_u_x2591_ 1
     x1644 x2434 1.2028085579828894e-06
     x1644 c_u_x2591_ 1
     x1645 x2434 2.4056171159657784e-07
     x1645 c_u_x2591_ 1
     x1646 x2434 4.8112342319315557e-08
     x1646 c_u_x2591_ 1
     x1647 x2434 9.6224684638631083e-09
     x1647 c_u_x2591_ 1
     x1648 x2434 1.9244936927726213e-09
     x1648 c_u_x2591_ 1
     x1649 x2434 3.8489873855452417e-10
     x1649 c_u_x2591_ 1
     x1650 x2434 7.6979747710904821e-11
     x1650 c_u_x2591_ 1
     x1651 x2434 1.5395949542180958e-11
     x1651 c_u_x2591_ 1
     x1652 x2434 3.0791899084361916e-12
     x1652 c_u_x2591_ 1
     x1653 x2434 6.1583798168723813e-13
     x1653 c_u_x2591_ 1
     x1654 x2434 1.2316759633744758e-13
     x1654 c_u_x2591_ 1
     x1655 x2434 2.4633519267489517e-14
     x1655 c_u_x2591_ 1
     x1656 x2434 4.9267038534979018e-15
     x1656 c_u_x2591_ 1
     x1657 x2434 0.00075175534873930653
     x1657 c_u_x2592_ 1
     x1658 x2434 0.00015035106974786128
     x1658 c_u_x2592_ 1
     x1659 x2434 3.0070213949572246e-05
     x1659 c_u_x2592_ 1
     x1660 x2434 6.0140427899144488e-06
     x1660 c_u_x2592_ 1
     x1661 x2434 1.2028085579828894e-06
     x1661 c_u_x2592_ 1
     x1662 x2434 2.4056171159657784e-07
     x1662 c_u_x2592_ 1
     x1663 x2434 4.8112342319315557e-08
     x1663 c_u_x2592_ 1
     x1664 x2434 9.6224684638631083e-09
     x1664 c_u_x2592_ 1
     x1665 x2434 1.9244936927726213e-09
     x1665 c_u_x2592_ 1
     x1666 x2434 3.8489873855452417e-10
     x1666 c_u_x2592_ 1
     x1667 x2434 7.6979747710904821e-11
     x1667 c_u_x2592_ 1
     x1668 x2434 1.5395949542180958e-11
     x1668 c_u_x2592_ 1
     x1669 x2434 3.0791899084361916e-12
     x1669 c_u_x2592_ 1
     x1670 x2434 6.1583798168723813e-13
     x1670 c_u_x2592_ 1
     x1671 x2434 1.2316759633744758e-13
     x1671 c_u_x2592_ 1
     x1672 x2434 2.4633519267489517e-14
     x1672 c_u_x2592_ 1
     x1673 x2434 4.9267038534979018e-15
     x1673 c_u_x2592_ 1
     x1674 x2434 0.00075175534873930653
     x1674 c_u_x2593_ 1
     x1675 x2434 0.00015035106974786128
     x1675 c_u_x2593_ 1
     x1676 x2434 3.0070213949572246e-05
     x1676 c_u_x2593_ 1
     x1677 x2434 6.0140427899144488e-06
     x1677 c_u_x2593_ 1
     x1678 x2434 1.2028085579828894e-06
     x1678 c_u_x2593_ 1
     x1679 x2434 2.4056171159657784e-07
     x1679 c_u_x2593_ 1
     x1680 x2434 4.8112342319315557e-08
     x1680 c_u_x2593_ 1
     x1681 x2434 9.6224684638631083e-09
     x1681 c_u_x2593_ 1
     x1682 x2434 1.9244936927726213e-09
     x1682 c_u_x2593_ 1
     x1683 x2434 3.8489873855452417e-10
     x1683 c_u_x2593_ 1
     x1684 x2434 7.6979747710904821e-11
     x1684 c_u_x2593_ 1
     x1685 x2434 1.5395949542180958e-11
     x1685 c_u_x2593_ 1
     x1686 x2434 3.0791899084361916e-12
     x1686 c_u_x2593_ 1
     x1687 x2434 6.1583798168723813e-13
     x1687 c_u_x2593_ 1
     x1688 x2434 1.2316759633744758e-13
     x1688 c_u_x2593_ 1
     x1689 x2434 2.4633519267489517e-14
     x1689 c_u_x2593_ 1
     x1690 x2434 4.9267038534979018e-15
     x1690 c_u_x2593_ 1
     x1691 x2434 0.00015035106974786128
     x1691 c_u_x2594_ 1
     x1692 x2434 3.007021394957225e-05
     x1692 c_u_x2594_ 1
     x1693 x2434 6.0140427899144479e-06
     x1693 c_u_x2594_ 1
     x1694 x2434 1.2028085579828894e-06
     x1694 c_u_x2594_ 1
     x1695 x2434 2.4056171159657784e-07
     x1695 c_u_x2594_ 1
     x1696 x2434 4.8112342319315557e-08
     x1696 c_u_x2594_ 1
     x1697 x2434 9.62246846386311e-09
     x1697 c_u_x2594_ 1
     x1698 x2434 1.9244936927726217e-09
     x1698 c_u_x2594_ 1
     x1699 x2434 3.8489873855452417e-10
     x1699 c_u_x2594_ 1
     x1700 x2434 7.6979747710904821e-11
     x1700 c_u_x2594_ 1
     x1701 x2434 1.5395949542180962e-11
     x1701 c_u_x2594_ 1
     x1702 x2434 3.0791899084361912e-12
     x1702 c_u_x2594_ 1
     x1703 x2434 6.1583798168723813e-13
     x1703 c_u_x2594_ 1
     x1704 x2434 1.2316759633744761e-13
     x1704 c_u_x2594_ 1
     x1705 x2434 2.4633519267489514e-14
     x1705 c_u_x2594_ 1
     x1706 x2434 0.00075175534873930653
     x1706 c_u_x2595_ 1
     x1707 x2434 0.00015035106974786128
     x1707 c_u_x2595_ 1
     x1708 x2434 3.0070213949572246e-05
     x1708 c_u_x2595_ 1
     x1709 x2434 6.0140427899144488e-06
     x1709 c_u_x2595_ 1
     x1710 x2434 1.2028085579828894e-06
     x1710 c_u_x2595_ 1
     x1711 x2434 2.4056171159657784e-07
     x1711 c_u_x2595_ 1
     x1712 x2434 4.8112342319315557e-08
     x1712 c_u_x2595_ 1
     x1713 x2434 9.6224684638631083e-09
     x1713 c_u_x2595_ 1
     x1714 x2434 1.9244936927726213e-09
     x1714 c_u_x2595_ 1
     x1715 x2434 3.8489873855452417e-10
     x1715 c_u_x2595_ 1
     x1716 x2434 7.6979747710904821e-11
     x1716 c_u_x2595_ 1
     x1717 x2434 1.5395949542180958e-11
     x1717 c_u_x2595_ 1
     x1718 x2434 3.0791899084361916e-12
     x1718 c_u_x2595_ 1
     x1719 x2434 0.00015035106974786128
     x1719 c_u_x2596_ 1
     x1720 x2434 3.007021394957225e-05
     x1720 c_u_x2596_ 1
     x1721 x2434 6.0140427899144479e-06
     x1721 c_u_x2596_ 1
     x1722 x2434 1.2028085579828894e-06
     x1722 c_u_x2596_ 1
     x1723 x2434 2.4056171159657784e-07
     x1723 c_u_x2596_ 1
     x1724 x2434 4.8112342319315557e-08
     x1724 c_u_x2596_ 1
     x1725 x2434 9.62246846386311e-09
     x1725 c_u_x2596_ 1
     x1726 x2434 1.9244936927726217e-09
     x1726 c_u_x2596_ 1
     x1727 x2434 3.8489873855452417e-10
     x1727 c_u_x2596_ 1
     x1728 x2434 7.6979747710904821e-11
     x1728 c_u_x2596_ 1
     x1729 x2434 1.5395949542180962e-11
     x1729 c_u_x2596_ 1
     x1730 x2434 3.0791899084361912e-12
     x1730 c_u_x2596_ 1
     x1731 x2434 0.00075175534873930653
     x1731 c_u_x2597_ 1
     x1732 x2434 0.00015035106974786128
     x1732 c_u_x2597_ 1
     x1733 x2434 3.0070213949572246e-05
     x1733 c_u_x2597_ 1
     x1734 x2434 6.0140427899144488e-06
     x1734 c_u_x2597_ 1
     x1735 x2434 1.2028085579828894e-06
     x1735 c_u_x2597_ 1
     x1736 x2434 2.4056171159657784e-07
     x1736 c_u_x2597_ 1
     x1737 x2434 4.8112342319315557e-08
     x1737 c_u_x2597_ 1
     x1738 x2434 9.6224684638631083e-09
     x1738 c_u_x2597_ 1
     x1739 x2434 1.9244936927726213e-09
     x1739 c_u_x2597_ 1
     x1740 x2434 0.00015035106974786128
     x1740 c_u_x2598_ 1
     x1741 x2434 3.007021394957225e-05
     x1741 c_u_x2598_ 1
     x1742 x2434 6.0140427899144479e-06
     x1742 c_u_x2598_ 1
     x1743 x2434 1.2028085579828894e-06
     x1743 c_u_x2598_ 1
     x1744 x2434 2.4056171159657784e-07
     x1744 c_u_x2598_ 1
     x1745 x2434 4.8112342319315557e-08
     x1745 c_u_x2598_ 1
     x1746 x2434 9.62246846386311e-09
     x1746 c_u_x2598_ 1
     x1747 x2434 1.9244936927726217e-09
     x1747 c_u_x2598_ 1
     x1748 x2434 3.8489873855452417e-10
     x1748 c_u_x2598_ 1
     x1749 x2434 0.00075175534873930653
     x1749 c_u_x2599_ 1
     x1749 c_u_x2600_ 1
     x1750 x2434 0.00015035106974786128
     x1750 c_u_x2600_ 1
     x1751 x2434 3.0070213949572246e-05
     x1751 c_u_x2600_ 1
     x1752 x2434 6.0140427899144488e-06
     x1752 c_u_x2600_ 1
     x1753 x2434 1.2028085579828894e-06
     x1753 c_u_x2600_ 1
     x1754 x2434 2.4056171159657784e-07
     x1754 c_u_x2600_ 1
     x1755 x2434 0.00075175534873930653
     x1755 c_u_x2601_ 1
     x1755 c_u_x2602_ 1
     x1756 x2434 0.00015035106974786128
     x1756 c_u_x2602_ 1
     x1757 x2434 3.0070213949572246e-05
     x1757 c_u_x2602_ 1
     x1758 x2434 6.0140427899144488e-06
     x1758 c_u_x2602_ 1
     x1759 x2434 1.2028085579828894e-06
     x1759 c_u_x2602_ 1
     x1760 x2434 0.00075175534873930653
     x1760 c_u_x2603_ 1
     x1760 c_u_x2604_ 1
     x1761 x2434 0.00015035106974786128
     x1761 c_u_x2604_ 1
     x1762 x2434 3.0070213949572246e-05
     x1762 c_u_x2604_ 1
     x1763 x2434 0.00015035106974786128
     x1763 c_u_x2605_ 1
     x1764 x2434 3.007021394957225e-05
     x1764 c_u_x2605_ 1
     x1765 x2434 0.00015035106974786128
     x1765 c_u_x2606_ 1
     x1766 x2434 3.007021394957225e-05
     x1766 c_u_x2606_ 1
     x1767 x2434 6.0140427899144479e-06
     x1767 c_u_x2606_ 1
     x1768 x2434 1.2028085579828894e-06
     x1768 c_u_x2606_ 1
     x1769 x2434 2.4056171159657784e-07
     x1769 c_u_x2606_ 1
     x1770 x2434 4.8112342319315557e-08
     x1770 c_u_x2606_ 1
     x1771 x2434 0.00075175534873930653
     x1771 c_u_x2607_ 1
     x1772 x2434 0.00015035106974786128
     x1772 c_u_x2607_ 1
     x1773 x2434 3.0070213949572246e-05
     x1773 c_u_x2607_ 1
     x1774 x2434 6.0140427899144488e-06
     x1774 c_u_x2607_ 1
     x1775 x2434 1.2028085579828894e-06
     x1775 c_u_x2607_ 1
     x1776 x2434 2.4056171159657784e-07
     x1776 c_u_x2607_ 1
     x1777 x2434 4.8112342319315557e-08
     x1777 c_u_x2607_ 1
     x1778 x2434 9.6224684638631083e-09
     x1778 c_u_x2607_ 1
     x1779 x2434 1.9244936927726213e-09
     x1779 c_u_x2607_ 1
     x1780 x2434 3.8489873855452417e-10
     x1780 c_u_x2607_ 1
     x1781 x2434 0.00075175534873930653
     x1781 c_u_x2608_ 1
     x1782 x2434 0.00015035106974786128
     x1782 c_u_x2608_ 1
     x1783 x2434 3.0070213949572246e-05
     x1783 c_u_x2608_ 1
     x1784 x2434 6.0140427899144488e-06
     x1784 c_u_x2608_ 1
     x1785 x2434 1.2028085579828894e-06
     x1785 c_u_x2608_ 1
     x1786 x2434 2.4056171159657784e-07
     x1786 c_u_x2608_ 1
     x1787 x2434 4.8112342319315557e-08
     x1787 c_u_x2608_ 1
     x1788 x2434 9.6224684638631083e-09
     x1788 c_u_x2608_ 1
     x1789 x2434 1.9244936927726213e-09
     x1789 c_u_x2608_ 1
     x1790 x2434 3.8489873855452417e-10
     x1790 c_u_x2608_ 1
     x1791 x2434 7.6979747710904821e-11
     x1791 c_u_x2608_ 1
     x1792 x2434 0.00075175534873930653
     x1792 c_u_x2609_ 1
     x1793 x2434 0.00015035106974786128
     x1793 c_u_x2609_ 1
     x1794 x2434 3.0070213949572246e-05
     x1794 c_u_x2609_ 1
     x1795 x2434 6.0140427899144488e-06
     x1795 c_u_x2609_ 1
     x1796 x2434 1.2028085579828894e-06
     x1796 c_u_x2609_ 1
     x1797 x2434 2.4056171159657784e-07
     x1797 c_u_x2609_ 1
     x1798 x2434 4.8112342319315557e-08
     x1798 c_u_x2609_ 1
     x1799 x2434 9.6224684638631083e-09
     x1799 c_u_x2609_ 1
     x1800 x2434 1.9244936927726213e-09
     x1800 c_u_x2609_ 1
     x1801 x2434 3.8489873855452417e-10
     x1801 c_u_x2609_ 1
     x1802 x2434 7.6979747710904821e-11
     x1802 c_u_x2609_ 1
     x1803 x2434 1.5395949542180958e-11
     x1803 c_u_x2609_ 1
     x1804 x2434 3.0791899084361916e-12
     x1804 c_u_x2609_ 1
     x1805 x2434 6.1583798168723813e-13
     x1805 c_u_x2609_ 1
     x1806 x2434 1.2316759633744758e-13
     x1806 c_u_x2609_ 1
     x1807 x2434 0.00075175534873930653
     x1807 c_u_x2610_ 1
     x1808 x2434 0.00015035106974786128
     x1808 c_u_x2610_ 1
     x1809 x2434 3.0070213949572246e-05
     x1809 c_u_x2610_ 1
     x1810 x2434 6.0140427899144488e-06
     x1810 c_u_x2610_ 1
     x1811 x2434 1.2028085579828894e-06
     x1811 c_u_x2610_ 1
     x1812 x2434 2.4056171159657784e-07
     x1812 c_u_x2610_ 1
     x1813 x2434 4.8112342319315557e-08
     x1813 c_u_x2610_ 1
     x1814 x2434 9.6224684638631083e-09
     x1814 c_u_x2610_ 1
     x1815 x2434 1.9244936927726213e-09
     x1815 c_u_x2610_ 1
     x1816 x2434 3.8489873855452417e-10
     x1816 c_u_x2610_ 1
     x1817 x2434 7.6979747710904821e-11
     x1817 c_u_x2610_ 1
     x1818 x2434 1.5395949542180958e-11
     x1818 c_u_x2610_ 1
     x1819 x2434 3.0791899084361916e-12
     x1819 c_u_x2610_ 1
     x1820 x2434 6.1583798168723813e-13
     x1820 c_u_x2610_ 1
     x1821 x2434 1.2316759633744758e-13
     x1821 c_u_x2610_ 1
     x1822 x2434 2.4633519267489517e-14
     x1822 c_u_x2610_ 1
     x1823 x2434 4.9267038534979018e-15
     x1823 c_u_x2610_ 1
     x1824 x2434 0.00075175534873930653
     x1824 c_u_x2611_ 1
     x1825 x2434 0.00015035106974786128
     x1825 c_u_x2611_ 1
     x1826 x2434 3.0070213949572246e-05
     x1826 c_u_x2611_ 1
     x1827 x2434 6.0140427899144488e-06
     x1827 c_u_x2611_ 1
     x1828 x2434 1.2028085579828894e-06
     x1828 c_u_x2611_ 1
     x1829 x2434 2.4056171159657784e-07
     x1829 c_u_x2611_ 1
     x1830 x2434 4.8112342319315557e-08
     x1830 c_u_x2611_ 1
     x1831 x2434 9.6224684638631083e-09
     x1831 c_u_x2611_ 1
     x1832 x2434 1.9244936927726213e-09
     x1832 c_u_x2611_ 1
     x1833 x2434 3.8489873855452417e-10
     x1833 c_u_x2611_ 1
     x1834 x2434 7.6979747710904821e-11
     x1834 c_u_x2611_ 1
     x1835 x2434 1.5395949542180958e-11
     x1835 c_u_x2611_ 1
     x1836 x2434 3.0791899084361916e-12
     x1836 c_u_x2611_ 1
     x1837 x2434 6.1583798168723813e-13
     x1837 c_u_x2611_ 1
     x1838 x2434 1.2316759633744758e-13
     x1838 c_u_x2611_ 1
     x1839 x2434 2.4633519267489517e-14
     x1839 c_u_x2611_ 1
     x1840 x2434 4.9267038534979018e-15
     x1840 c_u_x2611_ 1
     x1841 x2434 0.00075175534873930653
     x1841 c_u_x2612_ 1
     x1842 x2434 0.00015035106974786128
     x1842 c_u_x2612_ 1
     x1843 x2434 3.0070213949572246e-05
     x1843 c_u_x2612_ 1
     x1844 x2434 6.0140427899144488e-06
     x1844 c_u_x2612_ 1
     x1845 x2434 1.2028085579828894e-06
     x1845 c_u_x2612_ 1
     x1846 x2434 2.4056171159657784e-07
     x1846 c_u_x2612_ 1
     x1847 x2434 4.8112342319315557e-08
     x1847 c_u_x2612_ 1
     x1848 x2434 9.6224684638631083e-09
     x1848 c_u_x2612_ 1
     x1849 x2434 1.9244936927726213e-09
     x1849 c_u_x2612_ 1
     x1850 x2434 3.8489873855452417e-10
     x1850 c_u_x2612_ 1
     x1851 x2434 7.6979747710904821e-11
     x1851 c_u_x2612_ 1
     x1852 x2434 1.5395949542180958e-11
     x1852 c_u_x2612_ 1
     x1853 x2434 3.0791899084361916e-12
     x1853 c_u_x2612_ 1
     x1854 x2434 6.1583798168723813e-13
     x1854 c_u_x2612_ 1
     x1855 x2434 1.2316759633744758e-13
     x1855 c_u_x2612_ 1
     x1856 x2434 0.00075175534873930653
     x1856 c_u_x2613_ 1
     x1857 x2434 0.00015035106974786128
     x1857 c_u_x2613_ 1
     x1858 x2434 3.0070213949572246e-05
     x1858 c_u_x2613_ 1
     x1859 x2434 6.0140427899144488e-06
     x1859 c_u_x2613_ 1
     x1860 x2434 1.2028085579828894e-06
     x1860 c_u_x2613_ 1
     x1861 x2434 2.4056171159657784e-07
     x1861 c_u_x2613_ 1
     x1862 x2434 4.8112342319315557e-08
     x1862 c_u_x2613_ 1
     x1863 x2434 9.6224684638631083e-09
     x1863 c_u_x2613_ 1
     x1864 x2434 1.9244936927726213e-09
     x1864 c_u_x2613_ 1
     x1865 x2434 3.8489873855452417e-10
     x1865 c_u_x2613_ 1
     x1866 x2434 7.6979747710904821e-11
     x1866 c_u_x2613_ 1
     x1867 x2434 1.5395949542180958e-11
     x1867 c_u_x2613_ 1
     x1868 x2434 3.0791899084361916e-12
     x1868 c_u_x2613_ 1
     x1869 x2434 0.00075175534873930653
     x1869 c_u_x2614_ 1
     x1870 x2434 0.00015035106974786128
     x1870 c_u_x2614_ 1
     x1871 x2434 3.0070213949572246e-05
     x1871 c_u_x2614_ 1
     x1872 x2434 6.0140427899144488e-06
     x1872 c_u_x2614_ 1
     x1873 x2434 1.2028085579828894e-06
     x1873 c_u_x2614_ 1
     x1874 x2434 2.4056171159657784e-07
     x1874 c_u_x2614_ 1
     x1875 x2434 4.8112342319315557e-08
     x1875 c_u_x2614_ 1
     x1876 x2434 9.6224684638631083e-09
     x1876 c_u_x2614_ 1
     x1877 x2434 1.9244936927726213e-09
     x1877 c_u_x2614_ 1
     x1878 x2434 3.8489873855452417e-10
     x1878 c_u_x2614_ 1
     x1879 x2434 7.6979747710904821e-11
     x1879 c_u_x2614_ 1
     x1880 x2434 1.5395949542180958e-11
     x1880 c_u_x2614_ 1
     x1881 x2434 3.0791899084361916e-12
     x1881 c_u_x2614_ 1
     x1882 x2434 0.00075175534873930653
     x1882 c_u_x2615_ 1
     x1883 x2434 0.00015035106974786128
     x1883 c_u_x2615_ 1
     x1884 x2434 3.0070213949572246e-05
     x1884 c_u_x2615_ 1
     x1885 x2434 6.0140427899144488e-06
     x1885 c_u_x2615_ 1
     x1886 x2434 1.2028085579828894e-06
     x1886 c_u_x2615_ 1
     x1887 x2434 2.4056171159657784e-07
     x1887 c_u_x2615_ 1
     x1888 x2434 4.8112342319315557e-08
     x1888 c_u_x2615_ 1
     x1889 x2434 9.6224684638631083e-09
     x1889 c_u_x2615_ 1
     x1890 x2434 1.9244936927726213e-09
     x1890 c_u_x2615_ 1
     x1891 x2434 3.8489873855452417e-10
     x1891 c_u_x2615_ 1
     x1892 x2434 7.6979747710904821e-11
     x1892 c_u_x2615_ 1
     x1893 x2434 1.5395949542180958e-11
     x1893 c_u_x2615_ 1
     x1894 x2434 3.0791899084361916e-12
     x1894 c_u_x2615_ 1
     x1895 x2434 0.00075175534873930653
     x1895 c_u_x2616_ 1
     x1896 x2434 0.00015035106974786128
     x1896 c_u_x2616_ 1
     x1897 x2434 3.0070213949572246e-05
     x1897 c_u_x2616_ 1
     x1898 x2434 6.0140427899144488e-06
     x1898 c_u_x2616_ 1
     x1899 x2434 1.2028085579828894e-06
     x1899 c_u_x2616_ 1
     x1900 x2434 2.4056171159657784e-07
     x1900 c_u_x2616_ 1
     x1901 x2434 4.8112342319315557e-08
     x1901 c_u_x2616_ 1
     x1902 x2434 9.6224684638631083e-09
     x1902 c_u_x2616_ 1
     x1903 x2434 1.9244936927726213e-09
     x1903 c_u_x2616_ 1
     x1904 x2434 3.8489873855452417e-10
     x1904 c_u_x2616_ 1
     x1905 x2434 0.00075175534873930653
     x1905 c_u_x2617_ 1
     x1906 x2434 0.00015035106974786128
     x1906 c_u_x2617_ 1
     x1907 x2434 3.0070213949572246e-05
     x1907 c_u_x2617_ 1
     x1908 x2434 6.0140427899144488e-06
     x1908 c_u_x2617_ 1
     x1909 x2434 1.2028085579828894e-06
     x1909 c_u_x2617_ 1
     x1910 x2434 2.4056171159657784e-07
     x1910 c_u_x2617_ 1
     x1911 x2434 4.8112342319315557e-08
     x1911 c_u_x2617_ 1
     x1912 x2434 9.6224684638631083e-09
     x1912 c_u_x2617_ 1
     x1913 x2434 0.00075175534873930653
     x1913 c_u_x2618_ 1
     x1914 x2434 0.00015035106974786128
     x1914 c_u_x2618_ 1
     x1915 x2434 3.0070213949572246e-05
     x1915 c_u_x2618_ 1
     x1916 x2434 6.0140427899144488e-06
     x1916 c_u_x2618_ 1
     x1917 x2434 1.2028085579828894e-06
     x1917 c_u_x2618_ 1
     x1918 x2434 2.4056171159657784e-07
     x1918 c_u_x2618_ 1
     x1919 x2434 0.00075175534873930653
     x1919 c_u_x2619_ 1
     x1920 x2434 0.00015035106974786128
     x1920 c_u_x2619_ 1
     x1921 x2434 3.0070213949572246e-05
     x1921 c_u_x2619_ 1
     x1922 x2434 6.0140427899144488e-06
     x1922 c_u_x2619_ 1
     x1923 x2434 0.00075175534873930653
     x1923 c_u_x2620_ 1
     x1923 c_u_x2621_ 1
     x1924 x2434 0.00015035106974786128
     x1924 c_u_x2621_ 1
     x1925 x2434 3.0070213949572246e-05
     x1925 c_u_x2621_ 1
     x1926 x2434 0.00075175534873930653
     x1926 c_u_x2622_ 1
     x1926 c_u_x2623_ 1
     x1927 x2434 0.00015035106974786128
     x1927 c_u_x2623_ 1
     x1928 x2434 3.0070213949572246e-05
     x1928 c_u_x2623_ 1
     x1929 x2434 0.00075175534873930653
     x1929 c_u_x2624_ 1
     x1929 c_u_x2625_ 1
     x1930 x2434 0.00015035106974786128
     x1930 c_u_x2625_ 1
     x1931 x2434 0.00075175534873930653
     x1931 c_u_x2626_ 1
     x1931 c_u_x2627_ 1
     x1932 x2434 0.00015035106974786128
     x1932 c_u_x2627_ 1
     x1933 x2434 3.0070213949572246e-05
     x1933 c_u_x2627_ 1
     x1934 x2434 6.0140427899144488e-06
     x1934 c_u_x2627_ 1
     x1935 x2434 0.00075175534873930653
     x1935 c_u_x2628_ 1
     x1935 c_u_x2629_ 1
     x1936 x2434 0.00015035106974786128
     x1936 c_u_x2629_ 1
     x1937 x2434 3.0070213949572246e-05
     x1937 c_u_x2629_ 1
     x1938 x2434 6.0140427899144488e-06
     x1938 c_u_x2629_ 1
     x1939 x2434 1.2028085579828894e-06
     x1939 c_u_x2629_ 1
     x1940 x2434 2.4056171159657784e-07
     x1940 c_u_x2629_ 1
     x1941 x2434 4.8112342319315557e-08
     x1941 c_u_x2629_ 1
     x1942 x2434 0.00075175534873930653
     x1942 c_u_x2630_ 1
     x1942 c_u_x2631_ 1
     x1943 x2434 0.00015035106974786128
     x1943 c_u_x2631_ 1
     x1944 x2434 3.0070213949572246e-05
     x1944 c_u_x2631_ 1
     x1945 x2434 6.0140427899144488e-06
     x1945 c_u_x2631_ 1
     x1946 x2434 1.2028085579828894e-06
     x1946 c_u_x2631_ 1
     x1947 x2434 2.4056171159657784e-07
     x1947 c_u_x2631_ 1
     x1948 x2434 4.8112342319315557e-08
     x1948 c_u_x2631_ 1
     x1949 x2434 9.6224684638631083e-09
     x1949 c_u_x2631_ 1
     x1950 x2434 1.9244936927726213e-09
     x1950 c_u_x2631_ 1
     x1951 x2434 0.00075175534873930653
     x1951 c_u_x2632_ 1
     x1951 c_u_x2633_ 1
     x1952 x2434 0.00015035106974786128
     x1952 c_u_x2633_ 1
     x1953 x2434 3.0070213949572246e-05
     x1953 c_u_x2633_ 1
     x1954 x2434 6.0140427899144488e-06
     x1954 c_u_x2633_ 1
     x1955 x2434 1.2028085579828894e-06
     x1955 c_u_x2633_ 1
     x1956 x2434 2.4056171159657784e-07
     x1956 c_u_x2633_ 1
     x1957 x2434 4.8112342319315557e-08
     x1957 c_u_x2633_ 1
     x1958 x2434 9.6224684638631083e-09
     x1958 c_u_x2633_ 1
     x1959 x2434 1.9244936927726213e-09
     x1959 c_u_x2633_ 1
     x1960 x2434 3.8489873855452417e-10
     x1960 c_u_x2633_ 1
     x1961 x2434 7.6979747710904821e-11
     x1961 c_u_x2633_ 1
     x1962 x2434 1.5395949542180958e-11
     x1962 c_u_x2633_ 1
     x1963 x2434 3.0791899084361916e-12
     x1963 c_u_x2633_ 1
     x1964 x2434 0.00075175534873930653
     x1964 c_u_x2634_ 1
     x1965 x2434 0.00015035106974786128
     x1965 c_u_x2634_ 1
     x1966 x2434 3.0070213949572246e-05
     x1966 c_u_x2634_ 1
     x1967 x2434 6.0140427899144488e-06
     x1967 c_u_x2634_ 1
     x1968 x2434 1.2028085579828894e-06
     x1968 c_u_x2634_ 1
     x1969 x2434 2.4056171159657784e-07
     x1969 c_u_x2634_ 1
     x1970 x2434 4.8112342319315557e-08
     x1970 c_u_x2634_ 1
     x1971 x2434 9.6224684638631083e-09
     x1971 c_u_x2634_ 1
     x1972 x2434 1.9244936927726213e-09
     x1972 c_u_x2634_ 1
     x1973 x2434 3.8489873855452417e-10
     x1973 c_u_x2634_ 1
     x1974 x2434 7.6979747710904821e-11
     x1974 c_u_x2634_ 1
     x1975 x2434 1.5395949542180958e-11
     x1975 c_u_x2634_ 1
     x1976 x2434 3.0791899084361916e-12
     x1976 c_u_x2634_ 1
     x1977 x2434 6.1583798168723813e-13
     x1977 c_u_x2634_ 1
     x1978 x2434 0.00075175534873930653
     x1978 c_u_x2635_ 1
     x1979 x2434 0.00015035106974786128
     x1979 c_u_x2635_ 1
     x1980 x2434 3.0070213949572246e-05
     x1980 c_u_x2635_ 1
     x1981 x2434 6.0140427899144488e-06
     x1981 c_u_x2635_ 1
     x1982 x2434 1.2028085579828894e-06
     x1982 c_u_x2635_ 1
     x1983 x2434 2.4056171159657784e-07
     x1983 c_u_x2635_ 1
     x1984 x2434 4.8112342319315557e-08
     x1984 c_u_x2635_ 1
     x1985 x2434 9.6224684638631083e-09
     x1985 c_u_x2635_ 1
     x1986 x2434 1.9244936927726213e-09
     x1986 c_u_x2635_ 1
     x1987 x2434 3.8489873855452417e-10
     x1987 c_u_x2635_ 1
     x1988 x2434 7.6979747710904821e-11
     x1988 c_u_x2635_ 1
     x1989 x2434 1.5395949542180958e-11
     x1989 c_u_x2635_ 1
     x1990 x2434 0.00075175534873930653
     x1990 c_u_x2636_ 1
     x1991 x2434 0.00015035106974786128
     x1991 c_u_x2636_ 1
     x1992 x2434 3.0070213949572246e-05
     x1992 c_u_x2636_ 1
     x1993 x2434 6.0140427899144488e-06
     x1993 c_u_x2636_ 1
     x1994 x2434 1.2028085579828894e-06
     x1994 c_u_x2636_ 1
     x1995 x2434 2.4056171159657784e-07
     x1995 c_u_x2636_ 1
     x1996 x2434 4.8112342319315557e-08
     x1996 c_u_x2636_ 1
     x1997 x2434 9.6224684638631083e-09
     x1997 c_u_x2636_ 1
     x1998 x2434 1.9244936927726213e-09
     x1998 c_u_x2636_ 1
     x1999 x2434 3.8489873855452417e-10
     x1999 c_u_x2636_ 1
     x2000 x2434 7.6979747710904821e-11
     x2000 c_u_x2636_ 1
     x2001 x2434 1.5395949542180958e-11
     x2001 c_u_x2636_ 1
     x2002 x2434 0.00075175534873930653
     x2002 c_u_x2637_ 1
     x2003 x2434 0.00015035106974786128
     x2003 c_u_x2637_ 1
     x2004 x2434 3.0070213949572246e-05
     x2004 c_u_x2637_ 1
     x2005 x2434 6.0140427899144488e-06
     x2005 c_u_x2637_ 1
     x2006 x2434 1.2028085579828894e-06
     x2006 c_u_x2637_ 1
     x2007 x2434 2.4056171159657784e-07
     x2007 c_u_x2637_ 1
     x2008 x2434 4.8112342319315557e-08
     x2008 c_u_x2637_ 1
     x2009 x2434 9.6224684638631083e-09
     x2009 c_u_x2637_ 1
     x2010 x2434 1.9244936927726213e-09
     x2010 c_u_x2637_ 1
     x2011 x2434 3.8489873855452417e-10
     x2011 c_u_x2637_ 1
     x2012 x2434 7.6979747710904821e-11
     x2012 c_u_x2637_ 1
     x2013 x2434 1.5395949542180958e-11
     x2013 c_u_x2637_ 1
     x2014 x2434 3.0791899084361916e-12
     x2014 c_u_x2637_ 1
     x2015 x2434 0.00075175534873930653
     x2015 c_u_x2638_ 1
     x2016 x2434 0.00015035106974786128
     x2016 c_u_x2638_ 1
     x2017 x2434 3.0070213949572246e-05
     x2017 c_u_x2638_ 1
     x2018 x2434 6.0140427899144488e-06
     x2018 c_u_x2638_ 1
     x2019 x2434 1.2028085579828894e-06
     x2019 c_u_x2638_ 1
     x2020 x2434 2.4056171159657784e-07
     x2020 c_u_x2638_ 1
     x2021 x2434 4.8112342319315557e-08
     x2021 c_u_x2638_ 1
     x2022 x2434 9.6224684638631083e-09
     x2022 c_u_x2638_ 1
     x2023 x2434 1.9244936927726213e-09
     x2023 c_u_x2638_ 1
     x2024 x2434 3.8489873855452417e-10
     x2024 c_u_x2638_ 1
     x2025 x2434 7.6979747710904821e-11
     x2025 c_u_x2638_ 1
     x2026 x2434 1.5395949542180958e-11
     x2026 c_u_x2638_ 1
     x2027 x2434 3.0791899084361916e-12
     x2027 c_u_x2638_ 1
     x2028 x2434 0.00015035106974786128
     x2028 c_u_x2639_ 1
     x2029 x2434 3.007021394957225e-05
     x2029 c_u_x2639_ 1
     x2030 x2434 6.0140427899144479e-06
     x2030 c_u_x2639_ 1
     x2031 x2434 1.2028085579828894e-06
     x2031 c_u_x2639_ 1
     x2032 x2434 2.4056171159657784e-07
     x2032 c_u_x2639_ 1
     x2033 x2434 4.8112342319315557e-08
     x2033 c_u_x2639_ 1
     x2034 x2434 9.62246846386311e-09
     x2034 c_u_x2639_ 1
     x2035 x2434 1.9244936927726217e-09
     x2035 c_u_x2639_ 1
     x2036 x2434 3.8489873855452417e-10
     x2036 c_u_x2639_ 1
     x2037 x2434 0.00075175534873930653
     x2037 c_u_x2640_ 1
     x2038 x2434 0.00015035106974786128
     x2038 c_u_x2640_ 1
     x2039 x2434 3.0070213949572246e-05
     x2039 c_u_x2640_ 1
     x2040 x2434 6.0140427899144488e-06
     x2040 c_u_x2640_ 1
     x2041 x2434 0.00075175534873930653
     x2041 c_u_x2641_ 1
     x2041 c_u_x2642_ 1
     x2042 x2434 0.00015035106974786128
     x2042 c_u_x2642_ 1
     x2043 x2434 0.00075175534873930653
     x2043 c_u_x2643_ 1
     x2043 c_u_x2644_ 1
     x2044 x2434 0.00015035106974786128
     x2044 c_u_x2644_ 1
     x2045 x2434 3.0070213949572246e-05
     x2045 c_u_x2644_ 1
     x2046 x2434 6.0140427899144488e-06
     x2046 c_u_x2644_ 1
     x2047 x2434 0.00075175534873930653
     x2047 c_u_x2645_ 1
     x2047 c_u_x2646_ 1
     x2048 x2434 0.00015035106974786128
     x2048 c_u_x2646_ 1
     x2049 x2434 3.0070213949572246e-05
     x2049 c_u_x2646_ 1
     x2050 x2434 6.0140427899144488e-06
     x2050 c_u_x2646_ 1
     x2051 x2434 1.2028085579828894e-06
     x2051 c_u_x2646_ 1
     x2052 x2434 2.4056171159657784e-07
     x2052 c_u_x2646_ 1
     x2053 x2434 0.00075175534873930653
     x2053 c_u_x2647_ 1
     x2053 c_u_x2648_ 1
     x2054 x2434 0.00015035106974786128
     x2054 c_u_x2648_ 1
     x2055 x2434 3.0070213949572246e-05
     x2055 c_u_x2648_ 1
     x2056 x2434 6.0140427899144488e-06
     x2056 c_u_x2648_ 1
     x2057 x2434 1.2028085579828894e-06
     x2057 c_u_x2648_ 1
     x2058 x2434 2.4056171159657784e-07
     x2058 c_u_x2648_ 1
     x2059 x2434 0.00075175534873930653
     x2059 c_u_x2649_ 1
     x2059 c_u_x2650_ 1
     x2060 x2434 0.00015035106974786128
     x2060 c_u_x2650_ 1
     x2061 x2434 3.0070213949572246e-05
     x2061 c_u_x2650_ 1
     x2062 x2434 6.0140427899144488e-06
     x2062 c_u_x2650_ 1
     x2063 x2434 1.2028085579828894e-06
     x2063 c_u_x2650_ 1
     x2064 x2434 2.4056171159657784e-07
     x2064 c_u_x2650_ 1
     x2065 x2434 4.8112342319315557e-08
     x2065 c_u_x2650_ 1
     x2066 x2434 0.00075175534873930653
     x2066 c_u_x2651_ 1
     x2067 x2434 0.00015035106974786128
     x2067 c_u_x2651_ 1
     x2068 x2434 3.0070213949572246e-05
     x2068 c_u_x2651_ 1
     x2069 x2434 6.0140427899144488e-06
     x2069 c_u_x2651_ 1
     x2070 x2434 1.2028085579828894e-06
     x2070 c_u_x2651_ 1
     x2071 x2434 2.4056171159657784e-07
     x2071 c_u_x2651_ 1
     x2072 x2434 4.8112342319315557e-08
     x2072 c_u_x2651_ 1
     x2073 x2434 9.6224684638631083e-09
     x2073 c_u_x2651_ 1
     x2074 x2434 1.9244936927726213e-09
     x2074 c_u_x2651_ 1
     x2075 x2434 3.8489873855452417e-10
     x2075 c_u_x2651_ 1
     x2076 x2434 7.6979747710904821e-11
     x2076 c_u_x2651_ 1
     x2077 x2434 1.5395949542180958e-11
     x2077 c_u_x2651_ 1
     x2078 x2434 0.00075175534873930653
     x2078 c_u_x2652_ 1
     x2079 x2434 0.00015035106974786128
     x2079 c_u_x2652_ 1
     x2080 x2434 3.0070213949572246e-05
     x2080 c_u_x2652_ 1
     x2081 x2434 6.0140427899144488e-06
     x2081 c_u_x2652_ 1
     x2082 x2434 1.2028085579828894e-06
     x2082 c_u_x2652_ 1
     x2083 x2434 2.4056171159657784e-07
     x2083 c_u_x2652_ 1
     x2084 x2434 4.8112342319315557e-08
     x2084 c_u_x2652_ 1
     x2085 x2434 9.6224684638631083e-09
     x2085 c_u_x2652_ 1
     x2086 x2434 1.9244936927726213e-09
     x2086 c_u_x2652_ 1
     x2087 x2434 3.8489873855452417e-10
     x2087 c_u_x2652_ 1
     x2088 x2434 7.6979747710904821e-11
     x2088 c_u_x2652_ 1
     x2089 x2434 0.00075175534873930653
     x2089 c_u_x2653_ 1
     x2090 x2434 0.00015035106974786128
     x2090 c_u_x2653_ 1
     x2091 x2434 3.0070213949572246e-05
     x2091 c_u_x2653_ 1
     x2092 x2434 6.0140427899144488e-06
     x2092 c_u_x2653_ 1
     x2093 x2434 1.2028085579828894e-06
     x2093 c_u_x2653_ 1
     x2094 x2434 2.4056171159657784e-07
     x2094 c_u_x2653_ 1
     x2095 x2434 4.8112342319315557e-08
     x2095 c_u_x2653_ 1
     x2096 x2434 9.6224684638631083e-09
     x2096 c_u_x2653_ 1
     x2097 x2434 1.9244936927726213e-09
     x2097 c_u_x2653_ 1
     x2098 x2434 3.8489873855452417e-10
     x2098 c_u_x2653_ 1
     x2099 x2434 7.6979747710904821e-11
     x2099 c_u_x2653_ 1
     x2100 x2434 1.5395949542180958e-11
     x2100 c_u_x2653_ 1
     x2101 x2434 0.00075175534873930653
     x2101 c_u_x2654_ 1
     x2102 x2434 0.00015035106974786128
     x2102 c_u_x2654_ 1
     x2103 x2434 3.0070213949572246e-05
     x2103 c_u_x2654_ 1
     x2104 x2434 6.0140427899144488e-06
     x2104 c_u_x2654_ 1
     x2105 x2434 1.2028085579828894e-06
     x2105 c_u_x2654_ 1
     x2106 x2434 2.4056171159657784e-07
     x2106 c_u_x2654_ 1
     x2107 x2434 4.8112342319315557e-08
     x2107 c_u_x2654_ 1
     x2108 x2434 9.6224684638631083e-09
     x2108 c_u_x2654_ 1
     x2109 x2434 1.9244936927726213e-09
     x2109 c_u_x2654_ 1
     x2110 x2434 3.8489873855452417e-10
     x2110 c_u_x2654_ 1
     x2111 x2434 7.6979747710904821e-11
     x2111 c_u_x2654_ 1
     x2112 x2434 1.5395949542180958e-11
     x2112 c_u_x2654_ 1
     x2113 x2434 0.00075175534873930653
     x2113 c_u_x2655_ 1
     x2113 c_u_x2656_ 1
     x2114 x2434 0.00015035106974786128
     x2114 c_u_x2656_ 1
     x2115 x2434 3.0070213949572246e-05
     x2115 c_u_x2656_ 1
     x2116 x2434 6.0140427899144488e-06
     x2116 c_u_x2656_ 1
     x2117 x2434 1.2028085579828894e-06
     x2117 c_u_x2656_ 1
     x2118 x2434 2.4056171159657784e-07
     x2118 c_u_x2656_ 1
     x2119 x2434 4.8112342319315557e-08
     x2119 c_u_x2656_ 1
     x2120 x2434 0.00075175534873930653
     x2120 c_u_x2657_ 1
     x2120 c_u_x2658_ 1
     x2121 x2434 0.00015035106974786128
     x2121 c_u_x2658_ 1
     x2122 x2434 3.0070213949572246e-05
     x2122 c_u_x2658_ 1
     x2123 x2434 0.00075175534873930653
     x2123 c_u_x2659_ 1
     x2123 c_u_x2660_ 1
     x2124 x2434 0.00015035106974786128
     x2124 c_u_x2660_ 1
     x2125 x2434 3.0070213949572246e-05
     x2125 c_u_x2660_ 1
     x2126 x2434 6.0140427899144488e-06
     x2126 c_u_x2660_ 1
     x2127 x2434 1.2028085579828894e-06
     x2127 c_u_x2660_ 1
     x2128 x2434 2.4056171159657784e-07
     x2128 c_u_x2660_ 1
     x2129 x2434 4.8112342319315557e-08
     x2129 c_u_x2660_ 1
     x2130 x2434 0.0035933905669738851
     x2130 c_u_x2661_ 1
     x2130 c_u_x2662_ 1
     x2131 x2434 0.00071867811339477691
     x2131 c_u_x2662_ 1
     x2132 x2434 0.00014373562267895533
     x2132 c_u_x2662_ 1
     x2133 x2434 2.8747124535791064e-05
     x2133 c_u_x2662_ 1
     x2134 x2434 5.7494249071582107e-06
     x2134 c_u_x2662_ 1
     x2135 x2434 1.1498849814316419e-06
     x2135 c_u_x2662_ 1
     x2136 x2434 2.2997699628632835e-07
     x2136 c_u_x2662_ 1
     x2137 x2434 4.5995399257265658e-08
     x2137 c_u_x2662_ 1
     x2138 x2434 9.1990798514531297e-09
     x2138 c_u_x2662_ 1
     x2139 x2434 0.00075175534873930653
     x2139 c_u_x2663_ 1
     x2139 c_u_x2664_ 1
     x2140 x2434 0.00015035106974786128
     x2140 c_u_x2664_ 1
     x2141 x2434 3.0070213949572246e-05
     x2141 c_u_x2664_ 1
     x2142 x2434 6.0140427899144488e-06
     x2142 c_u_x2664_ 1
     x2143 x2434 1.2028085579828894e-06
     x2143 c_u_x2664_ 1
     x2144 x2434 2.4056171159657784e-07
     x2144 c_u_x2664_ 1
     x2145 x2434 4.8112342319315557e-08
     x2145 c_u_x2664_ 1
     x2146 x2434 9.6224684638631083e-09
     x2146 c_u_x2664_ 1
     x2147 x2434 1.9244936927726213e-09
     x2147 c_u_x2664_ 1
     x2148 x2434 0.00075175534873930653
     x2148 c_u_x2665_ 1
     x2148 c_u_x2666_ 1
     x2149 x2434 0.00015035106974786128
     x2149 c_u_x2666_ 1
     x2150 x2434 3.0070213949572246e-05
     x2150 c_u_x2666_ 1
     x2151 x2434 6.0140427899144488e-06
     x2151 c_u_x2666_ 1
     x2152 x2434 1.2028085579828894e-06
     x2152 c_u_x2666_ 1
     x2153 x2434 2.4056171159657784e-07
     x2153 c_u_x2666_ 1
     x2154 x2434 4.8112342319315557e-08
     x2154 c_u_x2666_ 1
     x2155 x2434 9.6224684638631083e-09
     x2155 c_u_x2666_ 1
     x2156 x2434 1.9244936927726213e-09
     x2156 c_u_x2666_ 1
     x2157 x2434 0.00075175534873930653
     x2157 c_u_x2667_ 1
     x2157 c_u_x2668_ 1
     x2158 x2434 0.00015035106974786128
     x2158 c_u_x2668_ 1
     x2159 x2434 3.0070213949572246e-05
     x2159 c_u_x2668_ 1
     x2160 x2434 6.0140427899144488e-06
     x2160 c_u_x2668_ 1
     x2161 x2434 1.2028085579828894e-06
     x2161 c_u_x2668_ 1
     x2162 x2434 2.4056171159657784e-07
     x2162 c_u_x2668_ 1
     x2163 x2434 4.8112342319315557e-08
     x2163 c_u_x2668_ 1
     x2164 x2434 9.6224684638631083e-09
     x2164 c_u_x2668_ 1
     x2165 x2434 1.9244936927726213e-09
     x2165 c_u_x2668_ 1
     x2166 x2434 0.00075175534873930653
     x2166 c_u_x2669_ 1
     x2166 c_u_x2670_ 1
     x2167 x2434 0.00015035106974786128
     x2167 c_u_x2670_ 1
     x2168 x2434 3.0070213949572246e-05
     x2168 c_u_x2670_ 1
     x2169 x2434 6.0140427899144488e-06
     x2169 c_u_x2670_ 1
     x2170 x2434 1.2028085579828894e-06
     x2170 c_u_x2670_ 1
     x2171 x2434 2.4056171159657784e-07
     x2171 c_u_x2670_ 1
     x2172 x2434 4.8112342319315557e-08
     x2172 c_u_x2670_ 1
     x2173 x2434 0.0064350257852084638
     x2173 c_u_x2671_ 1
     x2173 c_u_x2672_ 1
     x2174 x2434 0.0012870051570416925
     x2174 c_u_x2672_ 1
     x2175 x2434 0.00025740103140833842
     x2175 c_u_x2672_ 1
     x2176 x2434 0.0035933905669738851
     x2176 c_u_x2673_ 1
     x2176 c_u_x2674_ 1
     x2177 x2434 0.00071867811339477691
     x2177 c_u_x2674_ 1
     x2178 x2434 0.00075175534873930653
     x2178 c_u_x2675_ 1
     x2178 c_u_x2676_ 1
     x2179 x2434 0.00015035106974786128
     x2179 c_u_x2676_ 1
     x2180 x2434 3.0070213949572246e-05
     x2180 c_u_x2676_ 1
     x2181 x2434 6.0140427899144488e-06
     x2181 c_u_x2676_ 1
     x2182 x2434 0.00075175534873930653
     x2182 c_u_x2677_ 1
     x2182 c_u_x2678_ 1
     x2183 x2434 0.00015035106974786128
     x2183 c_u_x2678_ 1
     x2184 x2434 3.0070213949572246e-05
     x2184 c_u_x2678_ 1
     x2185 x2434 6.0140427899144488e-06
     x2185 c_u_x2678_ 1
     x2186 x2434 1.2028085579828894e-06
     x2186 c_u_x2678_ 1
     x2187 x2434 2.4056171159657784e-07
     x2187 c_u_x2678_ 1
     x2188 x2434 0.00075175534873930653
     x2188 c_u_x2679_ 1
     x2188 c_u_x2680_ 1
     x2189 x2434 0.00015035106974786128
     x2189 c_u_x2680_ 1
     x2190 x2434 3.0070213949572246e-05
     x2190 c_u_x2680_ 1
     x2191 x2434 6.0140427899144488e-06
     x2191 c_u_x2680_ 1
     x2192 x2434 1.2028085579828894e-06
     x2192 c_u_x2680_ 1
     x2193 x2434 2.4056171159657784e-07
     x2193 c_u_x2680_ 1
     x2194 x2434 4.8112342319315557e-08
     x2194 c_u_x2680_ 1
     x2195 x2434 0.00075175534873930653
     x2195 c_u_x2681_ 1
     x2195 c_u_x2682_ 1
     x2196 x2434 0.00015035106974786128
     x2196 c_u_x2682_ 1
     x2197 x2434 3.0070213949572246e-05
     x2197 c_u_x2682_ 1
     x2198 x2434 6.0140427899144488e-06
     x2198 c_u_x2682_ 1
     x2199 x2434 1.2028085579828894e-06
     x2199 c_u_x2682_ 1
     x2200 x2434 2.4056171159657784e-07
     x2200 c_u_x2682_ 1
     x2201 x2434 4.8112342319315557e-08
     x2201 c_u_x2682_ 1
     x2202 x2434 9.6224684638631083e-09
     x2202 c_u_x2682_ 1
     x2203 x2434 0.0035933905669738851
     x2203 c_u_x2683_ 1
     x2203 c_u_x2684_ 1
     x2204 x2434 0.00071867811339477691
     x2204 c_u_x2684_ 1
     x2205 x2434 0.00014373562267895533
     x2205 c_u_x2684_ 1
     x2206 x2434 2.8747124535791064e-05
     x2206 c_u_x2684_ 1
     x2207 x2434 5.7494249071582107e-06
     x2207 c_u_x2684_ 1
     x2208 x2434 1.1498849814316419e-06
     x2208 c_u_x2684_ 1
     x2209 x2434 2.2997699628632835e-07
     x2209 c_u_x2684_ 1
     x2210 x2434 4.5995399257265658e-08
     x2210 c_u_x2684_ 1
     x2211 x2434 0.00075175534873930653
     x2211 c_u_x2685_ 1
     x2211 c_u_x2686_ 1
     x2212 x2434 0.00015035106974786128
     x2212 c_u_x2686_ 1
     x2213 x2434 3.0070213949572246e-05
     x2213 c_u_x2686_ 1
     x2214 x2434 6.0140427899144488e-06
     x2214 c_u_x2686_ 1
     x2215 x2434 1.2028085579828894e-06
     x2215 c_u_x2686_ 1
     x2216 x2434 2.4056171159657784e-07
     x2216 c_u_x2686_ 1
     x2217 x2434 4.8112342319315557e-08
     x2217 c_u_x2686_ 1
     x2218 x2434 0.0035933905669738851
     x2218 c_u_x2687_ 1
     x2218 c_u_x2688_ 1
     x2219 x2434 0.00071867811339477691
     x2219 c_u_x2688_ 1
     x2220 x2434 0.00014373562267895533
     x2220 c_u_x2688_ 1
     x2221 x2434 2.8747124535791064e-05
     x2221 c_u_x2688_ 1
     x2222 x2434 5.7494249071582107e-06
     x2222 c_u_x2688_ 1
     x2223 x2434 1.1498849814316419e-06
     x2223 c_u_x2688_ 1
     x2224 x2434 0.00075175534873930653
     x2224 c_u_x2689_ 1
     x2224 c_u_x2690_ 1
     x2225 x2434 0.00015035106974786128
     x2225 c_u_x2690_ 1
     x2226 x2434 3.0070213949572246e-05
     x2226 c_u_x2690_ 1
     x2227 x2434 6.0140427899144488e-06
     x2227 c_u_x2690_ 1
     x2228 x2434 0.00075175534873930653
     x2228 c_u_x2691_ 1
     x2228 c_u_x2692_ 1
     x2229 x2434 0.00015035106974786128
     x2229 c_u_x2692_ 1
     x2230 x2434 0.00075175534873930653
     x2230 c_u_x2693_ 1
     x2230 c_u_x2694_ 1
     x2231 x2434 0.00015035106974786128
     x2231 c_u_x2694_ 1
     x2232 x2434 0.00075175534873930653
     x2232 c_u_x2695_ 1
     x2232 c_u_x2696_ 1
     x2233 x2434 0.00015035106974786128
     x2233 c_u_x2696_ 1
     x2234 x2434 3.0070213949572246e-05
     x2234 c_u_x2696_ 1
     x2235 x2434 0.0035933905669738851
     x2235 c_u_x2697_ 1
     x2235 c_u_x2698_ 1
     x2236 x2434 0.00071867811339477691
     x2236 c_u_x2698_ 1
     x2237 x2434 0.00014373562267895533
     x2237 c_u_x2698_ 1
     x2238 x2434 2.8747124535791064e-05
     x2238 c_u_x2698_ 1
     x2239 x2434 5.7494249071582107e-06
     x2239 c_u_x2698_ 1
     x2240 x2434 0.00075175534873930653
     x2240 c_u_x2699_ 1
     x2240 c_u_x2700_ 1
     x2241 x2434 0.00015035106974786128
     x2241 c_u_x2700_ 1
     x2242 x2434 3.0070213949572246e-05
     x2242 c_u_x2700_ 1
     x2243 x2434 6.0140427899144488e-06
     x2243 c_u_x2700_ 1
     x2244 x2434 1.2028085579828894e-06
     x2244 c_u_x2700_ 1
     x2245 x2434 2.4056171159657784e-07
     x2245 c_u_x2700_ 1
     x2246 x2434 0.0035933905669738851
     x2246 c_u_x2701_ 1
     x2246 c_u_x2702_ 1
     x2247 x2434 0.00071867811339477691
     x2247 c_u_x2702_ 1
     x2248 x2434 0.00014373562267895533
     x2248 c_u_x2702_ 1
     x2249 x2434 2.8747124535791064e-05
     x2249 c_u_x2702_ 1
     x2250 x2434 5.7494249071582107e-06
     x2250 c_u_x2702_ 1
     x2251 x2434 1.1498849814316419e-06
     x2251 c_u_x2702_ 1
     x2252 x2434 2.2997699628632835e-07
     x2252 c_u_x2702_ 1
     x2253 x2434 0.00075175534873930653
     x2253 c_u_x2703_ 1
     x2253 c_u_x2704_ 1
     x2254 x2434 0.00015035106974786128
     x2254 c_u_x2704_ 1
     x2255 x2434 3.0070213949572246e-05
     x2255 c_u_x2704_ 1
     x2256 x2434 6.0140427899144488e-06
     x2256 c_u_x2704_ 1
     x2257 x2434 1.2028085579828894e-06
     x2257 c_u_x2704_ 1
     x2258 x2434 2.4056171159657784e-07
     x2258 c_u_x2704_ 1
     x2259 x2434 4.8112342319315557e-08
     x2259 c_u_x2704_ 1
     x2260 x2434 0.00075175534873930653
     x2260 c_u_x2705_ 1
     x2260 c_u_x2706_ 1
     x2261 x2434 0.00015035106974786128
     x2261 c_u_x2706_ 1
     x2262 x2434 3.0070213949572246e-05
     x2262 c_u_x2706_ 1
     x2263 x2434 6.0140427899144488e-06
     x2263 c_u_x2706_ 1
     x2264 x2434 1.2028085579828894e-06
     x2264 c_u_x2706_ 1
     x2265 x2434 2.4056171159657784e-07
     x2265 c_u_x2706_ 1
     x2266 x2434 0.0035933905669738851
     x2266 c_u_x2707_ 1
     x2266 c_u_x2708_ 1
     x2267 x2434 0.00071867811339477691
     x2267 c_u_x2708_ 1
     x2268 x2434 0.00014373562267895533
     x2268 c_u_x2708_ 1
     x2269 x2434 2.8747124535791064e-05
     x2269 c_u_x2708_ 1
     x2270 x2434 5.7494249071582107e-06
     x2270 c_u_x2708_ 1
     x2271 x2434 0.0064350257852084638
     x2271 c_u_x2709_ 1
     x2271 c_u_x2710_ 1
     x2272 x2434 0.0012870051570416925
     x2272 c_u_x2710_ 1
     x2273 x2434 0.00025740103140833842
     x2273 c_u_x2710_ 1
     x2274 x2434 0.00075175534873930653
     x2274 c_u_x2711_ 1
     x2274 c_u_x2712_ 1
     x2275 x2434 0.00015035106974786128
     x2275 c_u_x2712_ 1
     x2276 x2434 0.00075175534873930653
     x2276 c_u_x2713_ 1
     x2276 c_u_x2714_ 1
     x2277 x2434 0.00015035106974786128
     x2277 c_u_x2714_ 1
     x2278 x2434 3.0070213949572246e-05
     x2278 c_u_x2714_ 1
     x2279 x2434 0.00075175534873930653
     x2279 c_u_x2715_ 1
     x2279 c_u_x2716_ 1
     x2280 x2434 0.00015035106974786128
     x2280 c_u_x2716_ 1
     x2281 x2434 3.0070213949572246e-05
     x2281 c_u_x2716_ 1
     x2282 x2434 6.0140427899144488e-06
     x2282 c_u_x2716_ 1
     x2283 x2434 0.00075175534873930653
     x2283 c_u_x2717_ 1
     x2283 c_u_x2718_ 1
     x2284 x2434 0.00015035106974786128
     x2284 c_u_x2718_ 1
     x2285 x2434 3.0070213949572246e-05
     x2285 c_u_x2718_ 1
     x2286 x2434 6.0140427899144488e-06
     x2286 c_u_x2718_ 1
     x2287 x2434 0.0035933905669738851
     x2287 c_u_x2719_ 1
     x2287 c_u_x2720_ 1
     x2288 x2434 0.00071867811339477691
     x2288 c_u_x2720_ 1
     x2289 x2434 0.00014373562267895533
     x2289 c_u_x2720_ 1
     x2290 x2434 2.8747124535791064e-05
     x2290 c_u_x2720_ 1
     x2291 x2434 5.7494249071582107e-06
     x2291 c_u_x2720_ 1
     x2292 x2434 0.0035933905669738851
     x2292 c_u_x2721_ 1
     x2292 c_u_x2722_ 1
     x2293 x2434 0.00071867811339477691
     x2293 c_u_x2722_ 1
     x2294 x2434 0.00014373562267895533
     x2294 c_u_x2722_ 1
     x2295 x2434 2.8747124535791064e-05
     x2295 c_u_x2722_ 1
     x2296 x2434 5.7494249071582107e-06
     x2296 c_u_x2722_ 1
     x2297 x2434 0.012118296221677621
     x2297 c_u_x2723_ 1
     x2297 c_u_x2724_ 1
     x2298 x2434 0.0024236592443355239
     x2298 c_u_x2724_ 1
     x2299 x2434 0.00048473184886710461
     x2299 c_u_x2724_ 1
     x2300 x2434 9.6946369773420911e-05
     x2300 c_u_x2724_ 1
     x2301 x2434 0.0035933905669738851
     x2301 c_u_x2725_ 1
     x2301 c_u_x2726_ 1
     x2302 x2434 0.00071867811339477691
     x2302 c_u_x2726_ 1
     x2303 x2434 0.00014373562267895533
     x2303 c_u_x2726_ 1
     x2304 x2434 2.8747124535791064e-05
     x2304 c_u_x2726_ 1
     x2305 x2434 0.0064350257852084638
     x2305 c_u_x2727_ 1
     x2305 c_u_x2728_ 1
     x2306 x2434 0.0012870051570416925
     x2306 c_u_x2728_ 1
     x2307 x2434 0.00025740103140833842
     x2307 c_u_x2728_ 1
     x2308 x2434 0.0035933905669738851
     x2308 c_u_x2729_ 1
     x2308 c_u_x2730_ 1
     x2309 x2434 0.00071867811339477691
     x2309 c_u_x2730_ 1
     x2310 x2434 0.0064350257852084638
     x2310 c_u_x2731_ 1
     x2310 c_u_x2732_ 1
     x2311 x2434 0.0012870051570416925
     x2311 c_u_x2732_ 1
     x2312 x2434 0.0149599314399122
     x2312 c_u_x2733_ 1
     x2312 c_u_x2734_ 1
     x2313 x2434 0.0029919862879824394
     x2313 c_u_x2734_ 1
     x2314 x2434 0.0035933905669738851
     x2314 c_u_x2735_ 1
     x2314 c_u_x2736_ 1
     x2315 x2434 0.00071867811339477691
     x2315 c_u_x2736_ 1
     x2316 x2434 0.0028416352182345783
     x2316 c_u_x2737_ 1
     x2316 c_u_x2738_ 1
     x2317 x2434 0.00056832704364691549
     x2317 c_u_x2738_ 1
     x2318 x2434 0.00011366540872938308
     x2318 c_u_x2738_ 1
     x2319 x2434 2.2733081745876612e-05
     x2319 c_u_x2738_ 1
     x2320 x2434 4.5466163491753211e-06
     x2320 c_u_x2738_ 1
     x2321 x2434 0.0028416352182345783
     x2321 c_u_x2739_ 1
     x2321 c_u_x2740_ 1
     x2322 x2434 0.00056832704364691549
     x2322 c_u_x2740_ 1
     x2323 x2434 0.00011366540872938308
     x2323 c_u_x2740_ 1
     x2324 x2434 2.2733081745876612e-05
     x2324 c_u_x2740_ 1
     x2325 x2434 4.5466163491753211e-06
     x2325 c_u_x2740_ 1
     x2326 x2434 9.093232698350641e-07
     x2326 c_u_x2740_ 1
     x2327 x2434 1.8186465396701276e-07
     x2327 c_u_x2740_ 1
     x2328 x2434 0.0056832704364691566
     x2328 c_u_x2741_ 1
     x2328 c_u_x2742_ 1
     x2329 x2434 0.001136654087293831
     x2329 c_u_x2742_ 1
     x2330 x2434 0.00022733081745876616
     x2330 c_u_x2742_ 1
     x2331 x2434 4.5466163491753225e-05
     x2331 c_u_x2742_ 1
     x2332 x2434 0.0056832704364691566
     x2332 c_u_x2743_ 1
     x2332 c_u_x2744_ 1
     x2333 x2434 0.001136654087293831
     x2333 c_u_x2744_ 1
     x2334 x2434 0.0028416352182345783
     x2334 c_u_x2745_ 1
     x2334 c_u_x2746_ 1
     x2335 x2434 0.00056832704364691549
     x2335 c_u_x2746_ 1
     x2336 x2434 0.00011366540872938308
     x2336 c_u_x2746_ 1
     x2337 x2434 2.2733081745876612e-05
     x2337 c_u_x2746_ 1
     x2338 x2434 4.5466163491753211e-06
     x2338 c_u_x2746_ 1
     x2339 x2434 9.093232698350641e-07
     x2339 c_u_x2746_ 1
     x2340 x2434 0.0028416352182345783
     x2340 c_u_x2747_ 1
     x2340 c_u_x2748_ 1
     x2341 x2434 0.00056832704364691549
     x2341 c_u_x2748_ 1
     x2342 x2434 0.00011366540872938308
     x2342 c_u_x2748_ 1
     x2343 x2434 2.2733081745876612e-05
     x2343 c_u_x2748_ 1
     x2344 x2434 4.5466163491753211e-06
     x2344 c_u_x2748_ 1
     x2345 x2434 0.0028416352182345783
     x2345 c_u_x2749_ 1
     x2345 c_u_x2750_ 1
     x2346 x2434 0.00056832704364691549
     x2346 c_u_x2750_ 1
     x2347 x2434 0.00011366540872938308
     x2347 c_u_x2750_ 1
     x2348 x2434 2.2733081745876612e-05
     x2348 c_u_x2750_ 1
     x2349 x2434 0.0028416352182345783
     x2349 c_u_x2751_ 1
     x2349 c_u_x2752_ 1
     x2350 x2434 0.00056832704364691549
     x2350 c_u_x2752_ 1
     x2351 x2434 0.00011366540872938308
     x2351 c_u_x2752_ 1
     x2352 x2434 2.2733081745876612e-05
     x2352 c_u_x2752_ 1
     x2353 x2434 4.5466163491753211e-06
     x2353 c_u_x2752_ 1
     x2354 x2434 9.093232698350641e-07
     x2354 c_u_x2752_ 1
     x2355 x2434 1.8186465396701276e-07
     x2355 c_u_x2752_ 1
     x2356 x2434 0.0056832704364691566
     x2356 c_u_x2753_ 1
     x2356 c_u_x2754_ 1
     x2357 x2434 0.001136654087293831
     x2357 c_u_x2754_ 1
     x2358 x2434 0.00022733081745876616
     x2358 c_u_x2754_ 1
     x2359 x2434 4.5466163491753225e-05
     x2359 c_u_x2754_ 1
     x2360 x2434 0.0028416352182345783
     x2360 c_u_x2755_ 1
     x2360 c_u_x2756_ 1
     x2361 x2434 0.00056832704364691549
     x2361 c_u_x2756_ 1
     x2362 x2434 0.00011366540872938308
     x2362 c_u_x2756_ 1
     x2363 x2434 0.0028416352182345783
     x2363 c_u_x2757_ 1
     x2363 c_u_x2758_ 1
     x2364 x2434 0.00056832704364691549
     x2364 c_u_x2758_ 1
     x2365 x2434 0.00011366540872938308
     x2365 c_u_x2758_ 1
     x2366 x2434 2.2733081745876612e-05
     x2366 c_u_x2758_ 1
     x2367 x2434 0.008524905654703735
     x2367 c_u_x2759_ 1
     x2367 c_u_x2760_ 1
     x2368 x2434 0.0017049811309407467
     x2368 c_u_x2760_ 1
     x2369 x2434 0.0005683270436469156
     x2369 c_u_x2761_ 1
     x2370 x2434 0.00011366540872938309
     x2370 c_u_x2761_ 1
     x2371 x2434 2.2733081745876612e-05
     x2371 c_u_x2761_ 1
     x2372 x2434 4.546616349175322e-06
     x2372 c_u_x2761_ 1
     x2373 x2434 9.093232698350641e-07
     x2373 c_u_x2761_ 1
     x2374 x2434 1.8186465396701279e-07
     x2374 c_u_x2761_ 1
     x2375 x2434 3.6372930793402548e-08
     x2375 c_u_x2761_ 1
     x2376 x2434 7.2745861586805088e-09
     x2376 c_u_x2761_ 1
     x2377 x2434 1.4549172317361014e-09
     x2377 c_u_x2761_ 1
     x2378 x2434 2.9098344634722023e-10
     x2378 c_u_x2761_ 1
     x2379 x2434 5.8196689269444034e-11
     x2379 c_u_x2761_ 1
     x2380 x2434 1.1639337853888803e-11
     x2380 c_u_x2761_ 1
     x2381 x2434 2.32786757077776e-12
     x2381 c_u_x2761_ 1
     x2382 x2434 0.0056832704364691566
     x2382 c_u_x2762_ 1
     x2382 c_u_x2763_ 1
     x2383 x2434 0.001136654087293831
     x2383 c_u_x2763_ 1
     x2384 x2434 0.00022733081745876616
     x2384 c_u_x2763_ 1
     x2385 x2434 0.0028416352182345783
     x2385 c_u_x2764_ 1
     x2385 c_u_x2765_ 1
     x2386 x2434 0.00056832704364691549
     x2386 c_u_x2765_ 1
     x2387 x2434 0.00011366540872938308
     x2387 c_u_x2765_ 1
     x2388 x2434 2.2733081745876612e-05
     x2388 c_u_x2765_ 1
     x2389 x2434 4.5466163491753211e-06
     x2389 c_u_x2765_ 1
     x2390 x2434 0.0028416352182345783
     x2390 c_u_x2766_ 1
     x2390 c_u_x2767_ 1
     x2391 x2434 0.00056832704364691549
     x2391 c_u_x2767_ 1
     x2392 x2434 0.00011366540872938308
     x2392 c_u_x2767_ 1
     x2393 x2434 2.2733081745876612e-05
     x2393 c_u_x2767_ 1
     x2394 x2434 4.5466163491753211e-06
     x2394 c_u_x2767_ 1
     x2395 x2434 9.093232698350641e-07
     x2395 c_u_x2767_ 1
     x2396 x2434 0.0028416352182345783
     x2396 c_u_x2768_ 1
     x2396 c_u_x2769_ 1
     x2397 x2434 0.00056832704364691549
     x2397 c_u_x2769_ 1
     x2398 x2434 0.00011366540872938308
     x2398 c_u_x2769_ 1
     x2399 x2434 0.0028416352182345783
     x2399 c_u_x2770_ 1
     x2400 x2434 0.00056832704364691549
     x2400 c_u_x2770_ 1
     x2401 x2434 0.00011366540872938308
     x2401 c_u_x2770_ 1
     x2402 x2434 2.2733081745876612e-05
     x2402 c_u_x2770_ 1
     x2403 x2434 4.5466163491753211e-06
     x2403 c_u_x2770_ 1
     x2404 x2434 9.093232698350641e-07
     x2404 c_u_x2770_ 1
     x2405 x2434 1.8186465396701276e-07
     x2405 c_u_x2770_ 1
     x2406 x2434 3.6372930793402548e-08
     x2406 c_u_x2770_ 1
     x2407 x2434 7.2745861586805072e-09
     x2407 c_u_x2770_ 1
     x2408 x2434 1.4549172317361012e-09
     x2408 c_u_x2770_ 1
     x2409 x2434 2.9098344634722018e-10
     x2409 c_u_x2770_ 1
     x2410 x2434 5.8196689269444021e-11
     x2410 c_u_x2770_ 1
     x2411 x2434 1.1639337853888803e-11
     x2411 c_u_x2770_ 1
     x2412 x2434 2.32786757077776e-12
     x2412 c_u_x2770_ 1
     x2413 x2434 0.0028416352182345783
     x2413 c_u_x2771_ 1
     x2413 c_u_x2772_ 1
     x2414 x2434 0.00056832704364691549
     x2414 c_u_x2772_ 1
     x2415 x2434 0.00011366540872938308
     x2415 c_u_x2772_ 1
     x2416 x2434 2.2733081745876612e-05
     x2416 c_u_x2772_ 1
     x2417 x2434 4.5466163491753211e-06
     x2417 c_u_x2772_ 1
     x2418 x2434 0.0028416352182345783
     x2418 c_u_x2773_ 1
     x2418 c_u_x2774_ 1
     x2419 x2434 0.00056832704364691549
     x2419 c_u_x2774_ 1
     x2420 x2434 0.00011366540872938308
     x2420 c_u_x2774_ 1
     x2421 x2434 2.2733081745876612e-05
     x2421 c_u_x2774_ 1
     x2422 x2434 4.5466163491753211e-06
     x2422 c_u_x2774_ 1
     x2423 x2434 9.093232698350641e-07
     x2423 c_u_x2774_ 1
     x2424 x2434 1.8186465396701276e-07
     x2424 c_u_x2774_ 1
     x2425 x2434 3.6372930793402548e-08
     x2425 c_u_x2774_ 1
     x2426 x2434 0.0028416352182345783
     x2426 c_u_x2775_ 1
     x2426 c_u_x2776_ 1
     x2427 x2434 0.00056832704364691549
     x2427 c_u_x2776_ 1
     x2428 x2434 0.00011366540872938308
     x2428 c_u_x2776_ 1
     x2429 x2434 2.2733081745876612e-05
     x2429 c_u_x2776_ 1
     x2430 x2434 0.0028416352182345783
     x2430 c_u_x2777_ 1
     x2430 c_u_x2778_ 1
     x2431 x2434 0.00056832704364691549
     x2431 c_u_x2778_ 1
     x2432 x2434 0.00011366540872938308
     x2432 c_u_x2778_ 1
     x2433 x2434 2.2733081745876612e-05
     x2433 c_u_x2778_ 1
RHS
     RHS c_e_x2435_ 1
     RHS c_e_x2436_ 1
     RHS c_e_x2437_ 0
     RHS c_e_x2438_ 0
     RHS c_e_x2439_ 0
     RHS c_e_x2440_ 0
     RHS c_e_x2441_ 0
     RHS c_e_x2442_ 0
     RHS c_e_x2443_ 0
     RHS c_e_x2444_ 0
     RHS c_e_x2445_ 0
     RHS c_e_x2446_ 0
     RHS c_e_x2447_ 0
     RHS c_u_x2448_ 0
     RHS c_e_x2449_ 0
     RHS c_u_x2450_ 0
     RHS c_e_x2451_ 0
     RHS c_u_x2452_ 0
     RHS c_e_x2453_ 0
     RHS c_u_x2454_ 0
     RHS c_e_x2455_ 0
     RHS c_u_x2456_ 0
     RHS c_e_x2457_ 0
     RHS c_u_x2458_ 0
     RHS c_e_x2459_ 0
     RHS c_u_x2460_ 0
     RHS c_e_x2461_ 0
     RHS c_u_x2462_ 0
     RHS c_e_x2463_ 0
     RHS c_u_x2464_ 0
     RHS c_e_x2465_ 0
     RHS c_u_x2466_ 0
     RHS c_e_x2467_ 0
     RHS c_u_x2468_ 0
     RHS c_e_x2469_ 0
     RHS c_u_x2470_ 0
     RHS c_e_x2471_ 0
     RHS c_u_x2472_ 0
     RHS c_e_x2473_ 0
     RHS c_u_x2474_ 0
     RHS c_e_x2475_ 0
     RHS c_u_x2476_ 0
     RHS c_e_x2477_ 0
     RHS c_u_x2478_ 0
     RHS c_e_x2479_ 0
     RHS c_u_x2480_ 0
     RHS c_e_x2481_ 0
     RHS c_u_x2482_ 0
     RHS c_e_x2483_ 0
     RHS c_u_x2484_ 0
     RHS c_e_x2485_ 0
     RHS c_u_x2486_ 0
     RHS c_e_x2487_ 0
     RHS c_u_x2488_ 0
     RHS c_e_x2489_ 0
     RHS c_u_x2490_ 0
     RHS c_e_x2491_ 0
     RHS c_u_x2492_ 0
     RHS c_e_x2493_ 0
     RHS c_u_x2494_ 0
     RHS c_e_x2495_ 0
     RHS c_u_x2496_ 0
     RHS c_e_x2497_ 0
     RHS c_u_x2498_ 0
     RHS c_e_x2499_ 0
     RHS c_u_x2500_ 0
     RHS c_e_x2501_ 0
     RHS c_u_x2502_ 0
     RHS c_e_x2503_ 0
     RHS c_e_x2504_ 0
     RHS c_e_x2505_ 0
     RHS c_e_x2506_ 0
     RHS c_e_x2507_ 0
     RHS c_e_x2508_ 0
     RHS c_e_x2509_ 0
     RHS c_u_x2510_ 0
     RHS c_e_x2511_ 0
     RHS c_u_x2512_ 0
     RHS c_e_x2513_ 0
     RHS c_u_x2514_ 0
     RHS c_e_x2515_ 0
     RHS c_u_x2516_ 0
     RHS c_e_x2517_ 0
     RHS c_u_x2518_ 0
     RHS c_e_x2519_ 0
     RHS c_u_x2520_ 0
     RHS c_e_x2521_ 0
     RHS c_u_x2522_ 0
     RHS c_e_x2523_ 0
     RHS c_u_x2524_ 0
     RHS c_e_x2525_ 0
     RHS c_u_x2526_ 0
     RHS c_e_x2527_ 0
     RHS c_u_x2528_ 0
     RHS c_e_x2529_ 0
     RHS c_u_x2530_ 0
     RHS c_e_x2531_ 0
     RHS c_u_x2532_ 0
     RHS c_e_x2533_ 0
     RHS c_u_x2534_ 0
     RHS c_e_x2535_ 0
     RHS c_u_x2536_ 0
     RHS c_e_x2537_ 0
     RHS c_u_x2538_ 0
     RHS c_e_x2539_ 0
     RHS c_u_x2540_ 0
     RHS c_e_x2541_ 0
     RHS c_u_x2542_ 0
     RHS c_e_x2543_ 0
     RHS c_u_x2544_ 0
     RHS c_e_x2545_ 0
     RHS c_u_x2546_ 0
     RHS c_e_x2547_ 0
     RHS c_u_x2548_ 0
     RHS c_e_x2549_ 0
     RHS c_u_x2550_ 0
     RHS c_e_x2551_ 0
     RHS c_u_x2552_ 0
     RHS c_e_x2553_ 0
     RHS c_u_x2554_ 0
     RHS c_e_x2555_ 0
     RHS c_u_x2556_ 0
     RHS c_e_x2557_ 0
     RHS c_u_x2558_ 0
     RHS c_e_x2559_ 0
     RHS c_u_x2560_ 0
     RHS c_e_x2561_ 0
     RHS c_u_x2562_ 0
     RHS c_u_x2563_ 0
     RHS c_u_x2564_ 0
     RHS c_u_x2565_ 0
     RHS c_u_x2566_ 0
     RHS c_u_x2567_ 0
     RHS c_u_x2568_ 0
     RHS c_u_x2569_ 0
     RHS c_u_x2570_ 0
     RHS c_u_x2571_ 0
     RHS c_u_x2572_ 0
     RHS c_u_x2573_ 0
     RHS c_u_x2574_ 0
     RHS c_u_x2575_ 0
     RHS c_u_x2576_ 0
     RHS c_u_x2577_ 0
     RHS c_u_x2578_ 0
     RHS c_u_x2579_ 0
     RHS c_u_x2580_ 0
     RHS c_u_x2581_ 0
     RHS c_u_x2582_ 0
     RHS c_u_x2583_ 0
     RHS c_u_x2584_ 0
     RHS c_u_x2585_ 0
     RHS c_u_x2586_ 0
     RHS c_u_x2587_ 0
     RHS c_u_x2588_ 0
     RHS c_u_x2589_ 0
     RHS c_u_x2590_ 0
     RHS c_u_x2591_ 0
     RHS c_u_x2592_ 0
     RHS c_u_x2593_ 0
     RHS c_u_x2594_ 0
     RHS c_u_x2595_ 0
     RHS c_u_x2596_ 0
     RHS c_u_x2597_ 0
     RHS c_u_x2598_ 0
     RHS c_u_x2599_ 0
     RHS c_u_x2600_ 0
     RHS c_u_x2601_ 0
     RHS c_u_x2602_ 0
     RHS c_u_x2603_ 0
     RHS c_u_x2604_ 0
     RHS c_u_x2605_ 0
     RHS c_u_x2606_ 0
     RHS c_u_x2607_ 0
     RHS c_u_x2608_ 0
     RHS c_u_x2609_ 0
     RHS c_u_x2610_ 0
     RHS c_u_x2611_ 0
     RHS c_u_x2612_ 0
     RHS c_u_x2613_ 0
     RHS c_u_x2614_ 0
     RHS c_u_x2615_ 0
     RHS c_u_x2616_ 0
     RHS c_u_x2617_ 0
     RHS c_u_x2618_ 0
     RHS c_u_x2619_ 0
     RHS c_u_x2620_ 0
     RHS c_u_x2621_ 0
     RHS c_u_x2622_ 0
     RHS c_u_x2623_ 0
     RHS c_u_x2624_ 0
     RHS c_u_x2625_ 0
     RHS c_u_x2626_ 0
     RHS c_u_x2627_ 0
     RHS c_u_x2628_ 0
     RHS c_u_x2629_ 0
     RHS c_u_x2630_ 0
     RHS c_u_x2631_ 0
     RHS c_u_x2632_ 0
     RHS c_u_x2633_ 0
     RHS c_u_x2634_ 0
     RHS c_u_x2635_ 0
     RHS c_u_x2636_ 0
     RHS c_u_x2637_ 0
     RHS c_u_x2638_ 0
     RHS c_u_x2639_ 0
     RHS c_u_x2640_ 0
     RHS c_u_x2641_ 0
     RHS c_u_x2642_ 0
     RHS c_u_x2643_ 0
     RHS c_u_x2644_ 0
     RHS c_u_x2645_ 0
     RHS c_u_x2646_ 0
     RHS c_u_x2647_ 0
     RHS c_u_x2648_ 0
     RHS c_u_x2649_ 0
     RHS c_u_x2650_ 0
     RHS c_u_x2651_ 0
     RHS c_u_x2652_ 0
     RHS c_u_x2653_ 0
     RHS c_u_x2654_ 0
     RHS c_u_x2655_ 0
     RHS c_u_x2656_ 0
     RHS c_u_x2657_ 0
     RHS c_u_x2658_ 0
     RHS c_u_x2659_ 0
     RHS c_u_x2660_ 0
     RHS c_u_x2661_ 0
     RHS c_u_x2662_ 0
     RHS c_u_x2663_ 0
     RHS c_u_x2664_ 0
     RHS c_u_x2665_ 0
     RHS c_u_x2666_ 0
     RHS c_u_x2667_ 0
     RHS c_u_x2668_ 0
     RHS c_u_x2669_ 0
     RHS c_u_x2670_ 0
     RHS c_u_x2671_ 0
     RHS c_u_x2672_ 0
     RHS c_u_x2673_ 0
     RHS c_u_x2674_ 0
     RHS c_u_x2675_ 0
     RHS c_u_x2676_ 0
     RHS c_u_x2677_ 0
     RHS c_u_x2678_ 0
     RHS c_u_x2679_ 0
     RHS c_u_x2680_ 0
     RHS c_u_x2681_ 0
     RHS c_u_x2682_ 0
     RHS c_u_x2683_ 0
     RHS c_u_x2684_ 0
     RHS c_u_x2685_ 0
     RHS c_u_x2686_ 0
     RHS c_u_x2687_ 0
     RHS c_u_x2688_ 0
     RHS c_u_x2689_ 0
     RHS c_u_x2690_ 0
     RHS c_u_x2691_ 0
     RHS c_u_x2692_ 0
     RHS c_u_x2693_ 0
     RHS c_u_x2694_ 0
     RHS c_u_x2695_ 0
     RHS c_u_x2696_ 0
     RHS c_u_x2697_ 0
     RHS c_u_x2698_ 0
     RHS c_u_x2699_ 0
     RHS c_u_x2700_ 0
     RHS c_u_x2701_ 0
     RHS c_u_x2702_ 0
     RHS c_u_x2703_ 0
     RHS c_u_x2704_ 0
     RHS c_u_x2705_ 0
     RHS c_u_x2706_ 0
     RHS c_u_x2707_ 0
     RHS c_u_x2708_ 0
     RHS c_u_x2709_ 0
     RHS c_u_x2710_ 0
     RHS c_u_x2711_ 0
     RHS c_u_x2712_ 0
     RHS c_u_x2713_ 0
     RHS c_u_x2714_ 0
     RHS c_u_x2715_ 0
     RHS c_u_x2716_ 0
     RHS c_u_x2717_ 0
     RHS c_u_x2718_ 0
     RHS c_u_x2719_ 0
     RHS c_u_x2720_ 0
     RHS c_u_x2721_ 0
     RHS c_u_x2722_ 0
     RHS c_u_x2723_ 0
     RHS c_u_x2724_ 0
     RHS c_u_x2725_ 0
     RHS c_u_x2726_ 0
     RHS c_u_x2727_ 0
     RHS c_u_x2728_ 0
     RHS c_u_x2729_ 0
     RHS c_u_x2730_ 0
     RHS c_u_x2731_ 0
     RHS c_u_x2732_ 0
     RHS c_u_x2733_ 0
     RHS c_u_x2734_ 0
     RHS c_u_x2735_ 0
     RHS c_u_x2736_ 0
     RHS c_u_x2737_ 0
     RHS c_u_x2738_ 0
     RHS c_u_x2739_ 0
     RHS c_u_x2740_ 0
     RHS c_u_x2741_ 0
     RHS c_u_x2742_ 0
     RHS c_u_x2743_ 0
     RHS c_u_x2744_ 0
     RHS c_u_x2745_ 0
     RHS c_u_x2746_ 0
     RHS c_u_x2747_ 0
     RHS c_u_x2748_ 0
     RHS c_u_x2749_ 0
     RHS c_u_x2750_ 0
     RHS c_u_x2751_ 0
     RHS c_u_x2752_ 0
     RHS c_u_x2753_ 0
     RHS c_u_x2754_ 0
     RHS c_u_x2755_ 0
     RHS c_u_x2756_ 0
     RHS c_u_x2757_ 0
     RHS c_u_x2758_ 0
     RHS c_u_x2759_ 0
     RHS c_u_x2760_ 0
     RHS c_u_x2761_ 0
     RHS c_u_x2762_ 0
     RHS c_u_x2763_ 0
     RHS c_u_x2764_ 0
     RHS c_u_x2765_ 0
     RHS c_u_x2766_ 0
     RHS c_u_x2767_ 0
     RHS c_u_x2768_ 0
     RHS c_u_x2769_ 0
     RHS c_u_x2770_ 0
     RHS c_u_x2771_ 0
     RHS c_u_x2772_ 0
     RHS c_u_x2773_ 0
     RHS c_u_x2774_ 0
     RHS c_u_x2775_ 0
     RHS c_u_x2776_ 0
     RHS c_u_x2777_ 0
     RHS c_u_x2778_ 0
     RHS c_u_x2779_ 1
     RHS c_u_x2780_ 1
     RHS c_u_x2781_ 1
     RHS c_u_x2782_ 1
     RHS c_u_x2783_ 1
     RHS c_u_x2784_ 1
     RHS c_u_x2785_ 1
     RHS c_u_x2786_ 1
     RHS c_u_x2787_ 1
     RHS c_u_x2788_ 1
     RHS c_u_x2789_ 1
     RHS c_u_x2790_ 1
     RHS c_u_x2791_ 1
     RHS c_u_x2792_ 1
     RHS c_u_x2793_ 1
     RHS c_u_x2794_ 1
     RHS c_u_x2795_ 1
     RHS c_u_x2796_ 1
     RHS c_u_x2797_ 1
     RHS c_u_x2798_ 1
     RHS c_u_x2799_ 1
     RHS c_u_x2800_ 1
     RHS c_u_x2801_ 1
     RHS c_u_x2802_ 1
     RHS c_u_x2803_ 1
     RHS c_u_x2804_ 1
     RHS c_u_x2805_ 1
     RHS c_u_x2806_ 1
     RHS c_u_x2807_ 1
     RHS c_u_x2808_ 1
     RHS c_u_x2809_ 1
     RHS c_u_x2810_ 1
     RHS c_u_x2811_ 1
     RHS c_u_x2812_ 1
     RHS c_u_x2813_ 1
     RHS c_u_x2814_ 1
     RHS c_u_x2815_ 1
     RHS c_u_x2816_ 1
     RHS c_u_x2817_ 1
     RHS c_u_x2818_ 1
     RHS c_u_x2819_ 1
     RHS c_u_x2820_ 1
     RHS c_u_x2821_ 1
     RHS c_u_x2822_ 1
     RHS c_u_x2823_ 1
     RHS c_u_x2824_ 1
     RHS c_u_x2825_ 1
     RHS c_u_x2826_ 1
     RHS c_u_x2827_ 1
     RHS c_u_x2828_ 1
     RHS c_u_x2829_ 1
     RHS c_u_x2830_ 1
     RHS c_u_x2831_ 1
     RHS c_u_x2832_ 1
     RHS c_u_x2833_ 1
     RHS c_u_x2834_ 1
     RHS c_u_x2835_ 1
     RHS c_u_x2836_ 1
     RHS c_u_x2837_ 1
     RHS c_u_x2838_ 1
     RHS c_u_x2839_ 1
     RHS c_u_x2840_ 1
     RHS c_u_x2841_ 1
     RHS c_u_x2842_ 1
     RHS c_u_x2843_ 1
     RHS c_u_x2844_ 1
     RHS c_u_x2845_ 1
     RHS c_u_x2846_ 1
     RHS c_u_x2847_ 1
     RHS c_u_x2848_ 1
     RHS c_u_x2849_ 1
     RHS c_u_x2850_ 1
     RHS c_u_x2851_ 1
     RHS c_u_x2852_ 1
     RHS c_u_x2853_ 1
     RHS c_u_x2854_ 1
     RHS c_u_x2855_ 1
     RHS c_u_x2856_ 1
     RHS c_u_x2857_ 1
     RHS c_u_x2858_ 1
     RHS c_u_x2859_ 1
     RHS c_u_x2860_ 1
     RHS c_u_x2861_ 1
     RHS c_u_x2862_ 1
     RHS c_u_x2863_ 1
     RHS c_u_x2864_ 1
     RHS c_u_x2865_ 1
     RHS c_u_x2866_ 1
     RHS c_u_x2867_ 1
     RHS c_u_x2868_ 1
     RHS c_u_x2869_ 1
     RHS c_u_x2870_ 1
     RHS c_u_x2871_ 1
     RHS c_u_x2872_ 1
     RHS c_u_x2873_ 1
     RHS c_u_x2874_ 1
     RHS c_u_x2875_ 1
     RHS c_u_x2876_ 1
     RHS c_u_x2877_ 1
     RHS c_u_x2878_ 1
     RHS c_u_x2879_ 1
     RHS c_u_x2880_ 1
     RHS c_u_x2881_ 1
     RHS c_u_x2882_ 1
     RHS c_u_x2883_ 1
     RHS c_u_x2884_ 1
     RHS c_u_x2885_ 1
     RHS c_u_x2886_ 1
     RHS c_u_x2887_ 1
     RHS c_u_x2888_ 1
     RHS c_u_x2889_ 1
     RHS c_u_x2890_ 1
     RHS c_u_x2891_ 1
     RHS c_u_x2892_ 1
     RHS c_u_x2893_ 1
     RHS c_u_x2894_ 1
     RHS c_u_x2895_ 1
     RHS c_u_x2896_ 1
     RHS c_u_x2897_ 1
     RHS c_u_x2898_ 1
     RHS c_u_x2899_ 1
     RHS c_u_x2900_ 1
     RHS c_u_x2901_ 1
     RHS c_u_x2902_ 1
     RHS c_u_x2903_ 1
     RHS c_u_x2904_ 1
     RHS c_u_x2905_ 1
     RHS c_u_x2906_ 1
     RHS c_u_x2907_ 1
     RHS c_u_x2908_ 1
     RHS c_u_x2909_ 1
     RHS c_u_x2910_ 1
     RHS c_u_x2911_ 1
     RHS c_u_x2912_ 1
     RHS c_u_x2913_ 1
     RHS c_u_x2914_ 1
     RHS c_u_x2915_ 1
     RHS c_u_x2916_ 1
     RHS c_u_x2917_ 1
     RHS c_u_x2918_ 1
     RHS c_u_x2919_ 1
     RHS c_u_x2920_ 1
     RHS c_u_x2921_ 1
     RHS c_u_x2922_ 1
     RHS c_u_x2923_ 1
     RHS c_u_x2924_ 1
     RHS c_u_x2925_ 1
     RHS c_u_x2926_ 1
     RHS c_u_x2927_ 1
     RHS c_u_x2928_ 1
     RHS c_u_x2929_ 1
     RHS c_u_x2930_ 1
     RHS c_u_x2931_ 1
     RHS c_u_x2932_ 1
     RHS c_u_x2933_ 1
     RHS c_u_x2934_ 1
     RHS c_u_x2935_ 1
     RHS c_u_x2936_ 1
     RHS c_u_x2937_ 1
     RHS c_u_x2938_ 1
     RHS c_u_x2939_ 1
     RHS c_u_x2940_ 1
     RHS c_u_x2941_ 1
     RHS c_u_x2942_ 1
     RHS c_u_x2943_ 1
     RHS c_u_x2944_ 1
     RHS c_u_x2945_ 1
     RHS c_u_x2946_ 1
     RHS c_u_x2947_ 1
     RHS c_u_x2948_ 1
     RHS c_u_x2949_ 1
     RHS c_u_x2950_ 1
     RHS c_u_x2951_ 1
     RHS c_u_x2952_ 1
     RHS c_u_x2953_ 1
     RHS c_u_x2954_ 1
     RHS c_u_x2955_ 1
     RHS c_u_x2956_ 1
     RHS c_u_x2957_ 1
     RHS c_u_x2958_ 1
     RHS c_u_x2959_ 1
     RHS c_u_x2960_ 1
     RHS c_u_x2961_ 1
     RHS c_u_x2962_ 1
     RHS c_u_x2963_ 1
     RHS c_u_x2964_ 1
     RHS c_u_x2965_ 1
     RHS c_u_x2966_ 1
     RHS c_u_x2967_ 1
     RHS c_u_x2968_ 1
     RHS c_u_x2969_ 1
     RHS c_u_x2970_ 1
     RHS c_u_x2971_ 1
     RHS c_u_x2972_ 1
     RHS c_u_x2973_ 1
     RHS c_u_x2974_ 1
     RHS c_u_x2975_ 1
     RHS c_u_x2976_ 1
     RHS c_u_x2977_ 1
     RHS c_u_x2978_ 1
     RHS c_u_x2979_ 1
     RHS c_u_x2980_ 1
     RHS c_u_x2981_ 1
     RHS c_u_x2982_ 1
     RHS c_u_x2983_ 1
     RHS c_u_x2984_ 1
     RHS c_u_x2985_ 1
     RHS c_u_x2986_ 1
     RHS c_u_x2987_ 1
     RHS c_u_x2988_ 1
     RHS c_u_x2989_ 1
     RHS c_u_x2990_ 1
     RHS c_u_x2991_ 1
     RHS c_u_x2992_ 1
     RHS c_u_x2993_ 1
     RHS c_u_x2994_ 1
     RHS c_u_x2995_ 1
     RHS c_u_x2996_ 1
     RHS c_u_x2997_ 1
     RHS c_u_x2998_ 1
     RHS c_u_x2999_ 1
     RHS c_u_x3000_ 1
     RHS c_u_x3001_ 1
     RHS c_u_x3002_ 1
     RHS c_u_x3003_ 1
     RHS c_u_x3004_ 1
     RHS c_u_x3005_ 1
     RHS c_u_x3006_ 1
     RHS c_u_x3007_ 1
     RHS c_u_x3008_ 1
     RHS c_u_x3009_ 1
     RHS c_u_x3010_ 1
     RHS c_u_x3011_ 1
     RHS c_u_x3012_ 1
     RHS c_u_x3013_ 1
     RHS c_u_x3014_ 1
     RHS c_u_x3015_ 1
     RHS c_u_x3016_ 1
     RHS c_u_x3017_ 1
     RHS c_u_x3018_ 1
     RHS c_u_x3019_ 1
     RHS c_u_x3020_ 1
     RHS c_u_x3021_ 1
     RHS c_u_x3022_ 1
     RHS c_u_x3023_ 1
     RHS c_u_x3024_ 1
     RHS c_u_x3025_ 1
     RHS c_u_x3026_ 1
     RHS c_u_x3027_ 1
     RHS c_u_x3028_ 1
     RHS c_u_x3029_ 1
     RHS c_u_x3030_ 1
     RHS c_u_x3031_ 1
     RHS c_u_x3032_ 1
     RHS c_u_x3033_ 1
     RHS c_u_x3034_ 1
     RHS c_u_x3035_ 1
     RHS c_u_x3036_ 1
     RHS c_u_x3037_ 1
     RHS c_u_x3038_ 1
     RHS c_u_x3039_ 1
     RHS c_u_x3040_ 1
     RHS c_u_x3041_ 1
     RHS c_u_x3042_ 1
     RHS c_u_x3043_ 1
     RHS c_u_x3044_ 1
     RHS c_u_x3045_ 1
     RHS c_u_x3046_ 1
     RHS c_u_x3047_ 1
     RHS c_u_x3048_ 1
     RHS c_u_x3049_ 1
     RHS c_u_x3050_ 1
     RHS c_u_x3051_ 1
     RHS c_u_x3052_ 1
     RHS c_u_x3053_ 1
     RHS c_u_x3054_ 1
     RHS c_u_x3055_ 1
     RHS c_u_x3056_ 1
     RHS c_u_x3057_ 1
     RHS c_u_x3058_ 1
     RHS c_u_x3059_ 1
     RHS c_u_x3060_ 1
     RHS c_u_x3061_ 1
     RHS c_u_x3062_ 1
     RHS c_u_x3063_ 1
     RHS c_u_x3064_ 1
     RHS c_u_x3065_ 1
     RHS c_u_x3066_ 1
     RHS c_u_x3067_ 1
     RHS c_u_x3068_ 1
     RHS c_u_x3069_ 1
     RHS c_u_x3070_ 1
     RHS c_u_x3071_ 1
     RHS c_u_x3072_ 1
     RHS c_u_x3073_ 1
     RHS c_u_x3074_ 1
     RHS c_u_x3075_ 1
     RHS c_u_x3076_ 1
     RHS c_u_x3077_ 1
     RHS c_u_x3078_ 1
     RHS c_u_x3079_ 1
     RHS c_u_x3080_ 1
     RHS c_u_x3081_ 1
     RHS c_u_x3082_ 1
     RHS c_u_x3083_ 1
     RHS c_u_x3084_ 1
     RHS c_u_x3085_ 1
     RHS c_u_x3086_ 1
     RHS c_u_x3087_ 1
     RHS c_u_x3088_ 1
     RHS c_u_x3089_ 1
     RHS c_u_x3090_ 1
     RHS c_u_x3091_ 1
     RHS c_u_x3092_ 1
     RHS c_u_x3093_ 1
     RHS c_u_x3094_ 1
     RHS c_u_x3095_ 1
     RHS c_u_x3096_ 1
     RHS c_u_x3097_ 1
     RHS c_u_x3098_ 1
     RHS c_u_x3099_ 1
     RHS c_u_x3100_ 1
     RHS c_u_x3101_ 1
     RHS c_u_x3102_ 1
     RHS c_u_x3103_ 1
     RHS c_u_x3104_ 1
     RHS c_u_x3105_ 1
     RHS c_u_x3106_ 1
     RHS c_u_x3107_ 1
     RHS c_u_x3108_ 1
     RHS c_u_x3109_ 1
     RHS c_u_x3110_ 1
     RHS c_u_x3111_ 1
     RHS c_u_x3112_ 1
     RHS c_u_x3113_ 1
     RHS c_u_x3114_ 1
     RHS c_u_x3115_ 1
     RHS c_u_x3116_ 1
     RHS c_u_x3117_ 1
     RHS c_u_x3118_ 1
     RHS c_u_x3119_ 1
     RHS c_u_x3120_ 1
     RHS c_u_x3121_ 1
     RHS c_u_x3122_ 1
     RHS c_u_x3123_ 1
     RHS c_u_x3124_ 1
     RHS c_u_x3125_ 1
     RHS c_u_x3126_ 1
     RHS c_u_x3127_ 1
     RHS c_u_x3128_ 1
     RHS c_u_x3129_ 1
     RHS c_u_x3130_ 1
     RHS c_u_x3131_ 1
     RHS c_u_x3132_ 1
     RHS c_u_x3133_ 1
     RHS c_u_x3134_ 1
     RHS c_u_x3135_ 1
     RHS c_u_x3136_ 1
     RHS c_u_x3137_ 1
     RHS c_u_x3138_ 1
     RHS c_u_x3139_ 1
     RHS c_u_x3140_ 1
     RHS c_u_x3141_ 1
     RHS c_u_x3142_ 1
     RHS c_u_x3143_ 1
     RHS c_u_x3144_ 1
     RHS c_u_x3145_ 1
     RHS c_u_x3146_ 1
     RHS c_u_x3147_ 1
     RHS c_u_x3148_ 1
     RHS c_u_x3149_ 1
     RHS c_u_x3150_ 1
     RHS c_u_x3151_ 1
     RHS c_u_x3152_ 1
     RHS c_u_x3153_ 1
     RHS c_u_x3154_ 1
     RHS c_u_x3155_ 1
     RHS c_u_x3156_ 1
     RHS c_u_x3157_ 1
     RHS c_u_x3158_ 1
     RHS c_u_x3159_ 1
     RHS c_u_x3160_ 1
     RHS c_u_x3161_ 1
     RHS c_u_x3162_ 1
     RHS c_u_x3163_ 1
     RHS c_u_x3164_ 1
     RHS c_u_x3165_ 1
     RHS c_u_x3166_ 1
     RHS c_u_x3167_ 1
     RHS c_u_x3168_ 1
     RHS c_u_x3169_ 1
     RHS c_u_x3170_ 1
     RHS c_u_x3171_ 1
     RHS c_u_x3172_ 1
     RHS c_u_x3173_ 1
     RHS c_u_x3174_ 1
     RHS c_u_x3175_ 1
     RHS c_u_x3176_ 1
     RHS c_u_x3177_ 1
     RHS c_u_x3178_ 1
     RHS c_u_x3179_ 1
     RHS c_u_x3180_ 1
     RHS c_u_x3181_ 1
     RHS c_u_x3182_ 1
     RHS c_u_x3183_ 1
     RHS c_u_x3184_ 1
     RHS c_u_x3185_ 1
     RHS c_u_x3186_ 1
     RHS c_u_x3187_ 1
     RHS c_u_x3188_ 1
     RHS c_u_x3189_ 1
     RHS c_u_x3190_ 1
     RHS c_u_x3191_ 1
     RHS c_u_x3192_ 1
     RHS c_u_x3193_ 1
     RHS c_u_x3194_ 1
     RHS c_u_x3195_ 1
     RHS c_u_x3196_ 1
     RHS c_u_x3197_ 1
     RHS c_u_x3198_ 1
     RHS c_u_x3199_ 1
     RHS c_u_x3200_ 1
     RHS c_u_x3201_ 1
     RHS c_u_x3202_ 1
     RHS c_u_x3203_ 1
     RHS c_u_x3204_ 1
     RHS c_u_x3205_ 1
     RHS c_u_x3206_ 1
     RHS c_u_x3207_ 1
     RHS c_u_x3208_ 1
     RHS c_u_x3209_ 1
     RHS c_u_x3210_ 1
     RHS c_u_x3211_ 1
     RHS c_u_x3212_ 1
     RHS c_u_x3213_ 1
     RHS c_u_x3214_ 1
     RHS c_u_x3215_ 1
     RHS c_u_x3216_ 1
     RHS c_u_x3217_ 1
     RHS c_u_x3218_ 1
     RHS c_u_x3219_ 1
     RHS c_u_x3220_ 1
     RHS c_u_x3221_ 1
     RHS c_u_x3222_ 1
     RHS c_u_x3223_ 1
     RHS c_u_x3224_ 1
     RHS c_u_x3225_ 1
     RHS c_u_x3226_ 1
     RHS c_u_x3227_ 1
     RHS c_u_x3228_ 1
     RHS c_u_x3229_ 1
     RHS c_u_x3230_ 1
     RHS c_u_x3231_ 1
     RHS c_u_x3232_ 1
     RHS c_u_x3233_ 1
     RHS c_u_x3234_ 1
     RHS c_u_x3235_ 1
     RHS c_u_x3236_ 1
     RHS c_u_x3237_ 1
     RHS c_u_x3238_ 1
     RHS c_u_x3239_ 1
     RHS c_u_x3240_ 1
     RHS c_u_x3241_ 1
     RHS c_u_x3242_ 1
     RHS c_u_x3243_ 1
     RHS c_u_x3244_ 1
     RHS c_u_x3245_ 1
     RHS c_u_x3246_ 1
     RHS c_u_x3247_ 1
     RHS c_u_x3248_ 1
     RHS c_u_x3249_ 1
     RHS c_u_x3250_ 1
     RHS c_u_x3251_ 1
     RHS c_u_x3252_ 1
     RHS c_u_x3253_ 1
     RHS c_u_x3254_ 1
     RHS c_u_x3255_ 1
     RHS c_u_x3256_ 1
     RHS c_u_x3257_ 1
     RHS c_u_x3258_ 1
     RHS c_u_x3259_ 1
     RHS c_u_x3260_ 1
     RHS c_u_x3261_ 1
     RHS c_u_x3262_ 1
     RHS c_u_x3263_ 1
     RHS c_u_x3264_ 1
     RHS c_u_x3265_ 1
     RHS c_u_x3266_ 1
     RHS c_u_x3267_ 1
     RHS c_u_x3268_ 1
     RHS c_u_x3269_ 1
     RHS c_u_x3270_ 1
     RHS c_u_x3271_ 1
     RHS c_u_x3272_ 1
     RHS c_u_x3273_ 1
     RHS c_u_x3274_ 1
     RHS c_u_x3275_ 1
     RHS c_u_x3276_ 1
     RHS c_u_x3277_ 1
     RHS c_u_x3278_ 1
     RHS c_u_x3279_ 1
     RHS c_u_x3280_ 1
     RHS c_u_x3281_ 1
     RHS c_u_x3282_ 1
     RHS c_u_x3283_ 1
     RHS c_u_x3284_ 1
     RHS c_u_x3285_ 1
     RHS c_u_x3286_ 1
     RHS c_u_x3287_ 1
     RHS c_u_x3288_ 1
     RHS c_u_x3289_ 1
     RHS c_u_x3290_ 1
     RHS c_u_x3291_ 1
     RHS c_u_x3292_ 1
     RHS c_u_x3293_ 1
     RHS c_u_x3294_ 1
     RHS c_u_x3295_ 1
     RHS c_u_x3296_ 1
     RHS c_u_x3297_ 1
     RHS c_u_x3298_ 1
     RHS c_u_x3299_ 1
     RHS c_u_x3300_ 1
     RHS c_u_x3301_ 1
     RHS c_u_x3302_ 1
     RHS c_u_x3303_ 1
     RHS c_u_x3304_ 1
     RHS c_u_x3305_ 1
     RHS c_u_x3306_ 1
     RHS c_u_x3307_ 1
     RHS c_u_x3308_ 1
     RHS c_u_x3309_ 1
     RHS c_u_x3310_ 1
     RHS c_u_x3311_ 1
     RHS c_u_x3312_ 1
     RHS c_u_x3313_ 1
     RHS c_u_x3314_ 1
     RHS c_u_x3315_ 1
     RHS c_u_x3316_ 1
     RHS c_u_x3317_ 1
     RHS c_u_x3318_ 1
     RHS c_u_x3319_ 1
     RHS c_u_x3320_ 1
     RHS c_u_x3321_ 1
     RHS c_u_x3322_ 1
     RHS c_u_x3323_ 1
     RHS c_u_x3324_ 1
     RHS c_u_x3325_ 1
     RHS c_u_x3326_ 1
     RHS c_u_x3327_ 1
     RHS c_u_x3328_ 1
     RHS c_u_x3329_ 1
     RHS c_u_x3330_ 1
     RHS c_u_x3331_ 1
     RHS c_u_x3332_ 1
     RHS c_u_x3333_ 1
     RHS c_u_x3334_ 1
     RHS c_u_x3335_ 1
     RHS c_u_x3336_ 1
     RHS c_u_x3337_ 1
     RHS c_u_x3338_ 1
     RHS c_u_x3339_ 1
     RHS c_u_x3340_ 1
     RHS c_u_x3341_ 1
     RHS c_u_x3342_ 1
     RHS c_u_x3343_ 1
     RHS c_u_x3344_ 1
     RHS c_u_x3345_ 1
     RHS c_u_x3346_ 1
     RHS c_u_x3347_ 1
     RHS c_u_x3348_ 1
     RHS c_u_x3349_ 1
     RHS c_u_x3350_ 1
     RHS c_u_x3351_ 1
     RHS c_u_x3352_ 1
     RHS c_u_x3353_ 1
     RHS c_u_x3354_ 1
     RHS c_u_x3355_ 1
     RHS c_u_x3356_ 1
     RHS c_u_x3357_ 1
     RHS c_u_x3358_ 1
     RHS c_u_x3359_ 1
     RHS c_u_x3360_ 1
     RHS c_u_x3361_ 1
     RHS c_u_x3362_ 1
     RHS c_u_x3363_ 1
     RHS c_u_x3364_ 1
     RHS c_u_x3365_ 1
     RHS c_u_x3366_ 1
     RHS c_u_x3367_ 1
     RHS c_u_x3368_ 1
     RHS c_u_x3369_ 1
     RHS c_u_x3370_ 1
     RHS c_u_x3371_ 1
     RHS c_u_x3372_ 1
     RHS c_u_x3373_ 1
     RHS c_u_x3374_ 1
     RHS c_u_x3375_ 1
     RHS c_u_x3376_ 1
     RHS c_u_x3377_ 1
     RHS c_u_x3378_ 1
     RHS c_u_x3379_ 1
     RHS c_u_x3380_ 1
     RHS c_u_x3381_ 1
     RHS c_u_x3382_ 1
     RHS c_u_x3383_ 1
     RHS c_u_x3384_ 1
     RHS c_u_x3385_ 1
     RHS c_u_x3386_ 1
     RHS c_u_x3387_ 1
     RHS c_u_x3388_ 1
     RHS c_u_x3389_ 1
     RHS c_u_x3390_ 1
     RHS c_u_x3391_ 1
     RHS c_u_x3392_ 1
     RHS c_u_x3393_ 1
     RHS c_u_x3394_ 1
     RHS c_u_x3395_ 1
     RHS c_u_x3396_ 1
     RHS c_u_x3397_ 1
     RHS c_u_x3398_ 1
     RHS c_u_x3399_ 1
     RHS c_u_x3400_ 1
     RHS c_u_x3401_ 1
     RHS c_u_x3402_ 1
     RHS c_u_x3403_ 1
     RHS c_u_x3404_ 1
     RHS c_u_x3405_ 1
     RHS c_u_x3406_ 1
     RHS c_u_x3407_ 1
     RHS c_u_x3408_ 1
     RHS c_u_x3409_ 1
     RHS c_u_x3410_ 1
     RHS c_u_x3411_ 1
     RHS c_u_x3412_ 1
     RHS c_u_x3413_ 1
     RHS c_u_x3414_ 1
     RHS c_u_x3415_ 1
     RHS c_u_x3416_ 1
     RHS c_u_x3417_ 1
     RHS c_u_x3418_ 1
     RHS c_u_x3419_ 1
     RHS c_u_x3420_ 1
     RHS c_u_x3421_ 1
     RHS c_u_x3422_ 1
     RHS c_u_x3423_ 1
     RHS c_u_x3424_ 1
     RHS c_u_x3425_ 1
     RHS c_u_x3426_ 1
     RHS c_u_x3427_ 1
     RHS c_u_x3428_ 1
     RHS c_u_x3429_ 1
     RHS c_u_x3430_ 1
     RHS c_u_x3431_ 1
     RHS c_u_x3432_ 1
     RHS c_u_x3433_ 1
     RHS c_u_x3434_ 1
     RHS c_u_x3435_ 1
     RHS c_u_x3436_ 1
     RHS c_u_x3437_ 1
     RHS c_u_x3438_ 1
     RHS c_u_x3439_ 1
     RHS c_u_x3440_ 1
     RHS c_u_x3441_ 1
     RHS c_u_x3442_ 1
     RHS c_u_x3443_ 1
     RHS c_u_x3444_ 1
     RHS c_u_x3445_ 1
     RHS c_u_x3446_ 1
     RHS c_u_x3447_ 1
     RHS c_u_x3448_ 1
     RHS c_u_x3449_ 1
     RHS c_u_x3450_ 1
     RHS c_u_x3451_ 1
     RHS c_u_x3452_ 1
     RHS c_u_x3453_ 1
     RHS c_u_x3454_ 1
     RHS c_u_x3455_ 1
     RHS c_u_x3456_ 1
     RHS c_u_x3457_ 1
     RHS c_u_x3458_ 1
     RHS c_u_x3459_ 1
     RHS c_u_x3460_ 1
     RHS c_u_x3461_ 1
     RHS c_u_x3462_ 1
     RHS c_u_x3463_ 1
     RHS c_u_x3464_ 1
     RHS c_u_x3465_ 1
     RHS c_u_x3466_ 1
     RHS c_u_x3467_ 1
     RHS c_u_x3468_ 1
     RHS c_u_x3469_ 1
     RHS c_u_x3470_ 1
     RHS c_u_x3471_ 1
     RHS c_u_x3472_ 1
     RHS c_u_x3473_ 1
     RHS c_u_x3474_ 1
     RHS c_u_x3475_ 1
     RHS c_u_x3476_ 1
     RHS c_u_x3477_ 1
     RHS c_u_x3478_ 1
     RHS c_u_x3479_ 1
     RHS c_u_x3480_ 1
     RHS c_u_x3481_ 1
     RHS c_u_x3482_ 1
     RHS c_u_x3483_ 1
     RHS c_u_x3484_ 1
     RHS c_u_x3485_ 1
     RHS c_u_x3486_ 1
     RHS c_u_x3487_ 1
     RHS c_u_x3488_ 1
     RHS c_u_x3489_ 1
     RHS c_u_x3490_ 1
     RHS c_u_x3491_ 1
     RHS c_u_x3492_ 1
     RHS c_u_x3493_ 1
     RHS c_u_x3494_ 1
     RHS c_u_x3495_ 1
     RHS c_u_x3496_ 1
     RHS c_u_x3497_ 1
     RHS c_u_x3498_ 1
     RHS c_u_x3499_ 1
     RHS c_u_x3500_ 1
     RHS c_u_x3501_ 1
     RHS c_u_x3502_ 1
     RHS c_u_x3503_ 1
     RHS c_u_x3504_ 1
     RHS c_u_x3505_ 1
     RHS c_u_x3506_ 1
     RHS c_u_x3507_ 1
     RHS c_u_x3508_ 1
     RHS c_u_x3509_ 1
     RHS c_u_x3510_ 1
     RHS c_u_x3511_ 1
     RHS c_u_x3512_ 1
     RHS c_u_x3513_ 1
     RHS c_u_x3514_ 1
     RHS c_u_x3515_ 1
     RHS c_u_x3516_ 1
     RHS c_u_x3517_ 1
     RHS c_u_x3518_ 1
     RHS c_u_x3519_ 1
     RHS c_u_x3520_ 1
     RHS c_u_x3521_ 1
     RHS c_u_x3522_ 1
     RHS c_u_x3523_ 1
     RHS c_u_x3524_ 1
     RHS c_u_x3525_ 1
     RHS c_u_x3526_ 1
     RHS c_u_x3527_ 1
     RHS c_u_x3528_ 1
     RHS c_u_x3529_ 1
     RHS c_u_x3530_ 1
     RHS c_u_x3531_ 1
     RHS c_u_x3532_ 1
     RHS c_u_x3533_ 1
     RHS c_u_x3534_ 1
     RHS c_u_x3535_ 1
     RHS c_u_x3536_ 1
     RHS c_u_x3537_ 1
     RHS c_u_x3538_ 1
     RHS c_u_x3539_ 1
     RHS c_u_x3540_ 1
     RHS c_u_x3541_ 1
     RHS c_u_x3542_ 1
     RHS c_u_x3543_ 1
     RHS c_u_x3544_ 1
     RHS c_u_x3545_ 1
     RHS c_u_x3546_ 1
     RHS c_u_x3547_ 1
     RHS c_u_x3548_ 1
     RHS c_u_x3549_ 1
     RHS c_u_x3550_ 1
     RHS c_u_x3551_ 1
     RHS c_u_x3552_ 1
     RHS c_u_x3553_ 1
     RHS c_u_x3554_ 1
     RHS c_u_x3555_ 1
     RHS c_u_x3556_ 1
     RHS c_u_x3557_ 1
     RHS c_u_x3558_ 1
     RHS c_u_x3559_ 1
     RHS c_u_x3560_ 1
     RHS c_u_x3561_ 1
     RHS c_u_x3562_ 1
     RHS c_u_x3563_ 1
     RHS c_u_x3564_ 1
     RHS c_u_x3565_ 1
     RHS c_u_x3566_ 1
     RHS c_u_x3567_ 1
     RHS c_u_x3568_ 1
     RHS c_u_x3569_ 1
     RHS c_u_x3570_ 1
     RHS c_u_x3571_ 1
     RHS c_u_x3572_ 1
     RHS c_u_x3573_ 1
     RHS c_u_x3574_ 1
     RHS c_u_x3575_ 1
     RHS c_u_x3576_ 1
     RHS c_u_x3577_ 1
     RHS c_u_x3578_ 1
     RHS c_u_x3579_ 1
     RHS c_u_x3580_ 1
     RHS c_u_x3581_ 1
     RHS c_u_x3582_ 1
     RHS c_u_x3583_ 1
     RHS c_u_x3584_ 1
     RHS c_u_x3585_ 1
     RHS c_u_x3586_ 1
     RHS c_u_x3587_ 1
     RHS c_u_x3588_ 1
     RHS c_u_x3589_ 1
     RHS c_u_x3590_ 1
     RHS c_u_x3591_ 1
     RHS c_u_x3592_ 1
     RHS c_u_x3593_ 1
     RHS c_u_x3594_ 1
     RHS c_u_x3595_ 1
     RHS c_u_x3596_ 1
     RHS c_u_x3597_ 1
     RHS c_u_x3598_ 1
     RHS c_u_x3599_ 1
     RHS c_u_x3600_ 1
     RHS c_u_x3601_ 1
     RHS c_u_x3602_ 1
     RHS c_u_x3603_ 1
     RHS c_u_x3604_ 1
     RHS c_u_x3605_ 1
     RHS c_u_x3606_ 1
     RHS c_u_x3607_ 1
     RHS c_u_x3608_ 1
     RHS c_u_x3609_ 1
     RHS c_u_x3610_ 1
     RHS c_u_x3611_ 1
     RHS c_u_x3612_ 1
     RHS c_u_x3613_ 1
     RHS c_u_x3614_ 1
     RHS c_u_x3615_ 1
     RHS c_u_x3616_ 1
     RHS c_u_x3617_ 1
     RHS c_u_x3618_ 1
     RHS c_u_x3619_ 1
     RHS c_u_x3620_ 1
     RHS c_u_x3621_ 1
     RHS c_u_x3622_ 1
     RHS c_u_x3623_ 1
     RHS c_u_x3624_ 1
     RHS c_u_x3625_ 1
     RHS c_u_x3626_ 1
     RHS c_u_x3627_ 1
     RHS c_u_x3628_ 1
     RHS c_u_x3629_ 1
     RHS c_u_x3630_ 1
     RHS c_u_x3631_ 1
     RHS c_u_x3632_ 1
     RHS c_u_x3633_ 1
     RHS c_u_x3634_ 1
     RHS c_u_x3635_ 1
     RHS c_u_x3636_ 1
     RHS c_u_x3637_ 1
     RHS c_u_x3638_ 1
     RHS c_u_x3639_ 1
     RHS c_u_x3640_ 1
     RHS c_u_x3641_ 1
     RHS c_u_x3642_ 1
     RHS c_u_x3643_ 1
     RHS c_u_x3644_ 1
     RHS c_u_x3645_ 1
     RHS c_u_x3646_ 1
     RHS c_u_x3647_ 1
     RHS c_u_x3648_ 1
     RHS c_u_x3649_ 1
     RHS c_u_x3650_ 1
     RHS c_u_x3651_ 1
     RHS c_u_x3652_ 1
     RHS c_u_x3653_ 1
     RHS c_u_x3654_ 1
     RHS c_u_x3655_ 1
     RHS c_u_x3656_ 1
     RHS c_u_x3657_ 1
     RHS c_u_x3658_ 1
     RHS c_u_x3659_ 1
     RHS c_u_x3660_ 1
     RHS c_u_x3661_ 1
     RHS c_u_x3662_ 1
     RHS c_u_x3663_ 1
     RHS c_u_x3664_ 1
     RHS c_u_x3665_ 1
     RHS c_u_x3666_ 1
     RHS c_u_x3667_ 1
     RHS c_u_x3668_ 1
     RHS c_u_x3669_ 1
     RHS c_u_x3670_ 1
     RHS c_u_x3671_ 1
     RHS c_u_x3672_ 1
     RHS c_u_x3673_ 1
     RHS c_u_x3674_ 1
     RHS c_u_x3675_ 1
     RHS c_u_x3676_ 1
     RHS c_u_x3677_ 1
     RHS c_u_x3678_ 1
     RHS c_u_x3679_ 1
     RHS c_u_x3680_ 1
     RHS c_u_x3681_ 1
     RHS c_u_x3682_ 1
     RHS c_u_x3683_ 1
     RHS c_u_x3684_ 1
     RHS c_u_x3685_ 1
     RHS c_u_x3686_ 1
     RHS c_u_x3687_ 1
     RHS c_u_x3688_ 1
     RHS c_u_x3689_ 1
     RHS c_u_x3690_ 1
     RHS c_u_x3691_ 1
     RHS c_u_x3692_ 1
     RHS c_u_x3693_ 1
     RHS c_u_x3694_ 1
     RHS c_u_x3695_ 1
     RHS c_u_x3696_ 1
     RHS c_u_x3697_ 1
     RHS c_u_x3698_ 1
     RHS c_u_x3699_ 1
     RHS c_u_x3700_ 1
     RHS c_u_x3701_ 1
     RHS c_u_x3702_ 1
     RHS c_u_x3703_ 1
     RHS c_u_x3704_ 1
     RHS c_u_x3705_ 1
     RHS c_u_x3706_ 1
     RHS c_u_x3707_ 1
     RHS c_u_x3708_ 1
     RHS c_u_x3709_ 1
     RHS c_u_x3710_ 1
     RHS c_u_x3711_ 1
     RHS c_u_x3712_ 1
     RHS c_u_x3713_ 1
     RHS c_u_x3714_ 1
     RHS c_u_x3715_ 1
     RHS c_u_x3716_ 1
     RHS c_u_x3717_ 1
     RHS c_u_x3718_ 1
     RHS c_u_x3719_ 1
     RHS c_u_x3720_ 1
     RHS c_u_x3721_ 1
     RHS c_u_x3722_ 1
     RHS c_u_x3723_ 1
     RHS c_u_x3724_ 1
     RHS c_u_x3725_ 1
     RHS c_u_x3726_ 1
     RHS c_u_x3727_ 1
     RHS c_u_x3728_ 1
     RHS c_u_x3729_ 1
     RHS c_u_x3730_ 1
     RHS c_u_x3731_ 1
     RHS c_u_x3732_ 1
     RHS c_u_x3733_ 1
     RHS c_u_x3734_ 1
     RHS c_u_x3735_ 1
     RHS c_u_x3736_ 1
     RHS c_u_x3737_ 1
     RHS c_u_x3738_ 1
     RHS c_u_x3739_ 1
     RHS c_u_x3740_ 1
     RHS c_u_x3741_ 1
     RHS c_u_x3742_ 1
     RHS c_u_x3743_ 1
     RHS c_u_x3744_ 1
     RHS c_u_x3745_ 1
     RHS c_u_x3746_ 1
     RHS c_u_x3747_ 1
     RHS c_u_x3748_ 1
     RHS c_u_x3749_ 1
     RHS c_u_x3750_ 1
     RHS c_u_x3751_ 1
     RHS c_u_x3752_ 1
     RHS c_u_x3753_ 1
     RHS c_u_x3754_ 1
     RHS c_u_x3755_ 1
     RHS c_u_x3756_ 1
     RHS c_u_x3757_ 1
     RHS c_u_x3758_ 1
     RHS c_u_x3759_ 1
     RHS c_u_x3760_ 1
     RHS c_u_x3761_ 1
     RHS c_u_x3762_ 1
     RHS c_u_x3763_ 1
     RHS c_u_x3764_ 1
     RHS c_u_x3765_ 1
     RHS c_u_x3766_ 1
     RHS c_u_x3767_ 1
     RHS c_u_x3768_ 1
     RHS c_u_x3769_ 1
     RHS c_u_x3770_ 1
     RHS c_u_x3771_ 1
     RHS c_u_x3772_ 1
     RHS c_u_x3773_ 1
     RHS c_u_x3774_ 1
     RHS c_u_x3775_ 1
     RHS c_u_x3776_ 1
     RHS c_u_x3777_ 1
     RHS c_u_x3778_ 1
     RHS c_u_x3779_ 1
     RHS c_u_x3780_ 1
     RHS c_u_x3781_ 1
     RHS c_u_x3782_ 1
     RHS c_u_x3783_ 1
     RHS c_u_x3784_ 1
     RHS c_u_x3785_ 1
     RHS c_u_x3786_ 1
     RHS c_u_x3787_ 1
     RHS c_u_x3788_ 1
     RHS c_u_x3789_ 1
     RHS c_u_x3790_ 1
     RHS c_u_x3791_ 1
     RHS c_u_x3792_ 1
     RHS c_u_x3793_ 1
     RHS c_u_x3794_ 1
     RHS c_u_x3795_ 1
     RHS c_u_x3796_ 1
     RHS c_u_x3797_ 1
     RHS c_u_x3798_ 1
     RHS c_u_x3799_ 1
     RHS c_u_x3800_ 1
     RHS c_u_x3801_ 1
     RHS c_u_x3802_ 1
     RHS c_u_x3803_ 1
     RHS c_u_x3804_ 1
     RHS c_u_x3805_ 1
     RHS c_u_x3806_ 1
     RHS c_u_x3807_ 1
     RHS c_u_x3808_ 1
     RHS c_u_x3809_ 1
     RHS c_u_x3810_ 1
     RHS c_u_x3811_ 1
     RHS c_u_x3812_ 1
     RHS c_u_x3813_ 1
     RHS c_u_x3814_ 1
     RHS c_u_x3815_ 1
     RHS c_u_x3816_ 1
     RHS c_u_x3817_ 1
     RHS c_u_x3818_ 1
     RHS c_u_x3819_ 1
     RHS c_u_x3820_ 1
     RHS c_u_x3821_ 1
     RHS c_u_x3822_ 1
     RHS c_u_x3823_ 1
     RHS c_u_x3824_ 1
     RHS c_u_x3825_ 1
     RHS c_u_x3826_ 1
     RHS c_u_x3827_ 1
     RHS c_u_x3828_ 1
     RHS c_u_x3829_ 1
     RHS c_u_x3830_ 1
     RHS c_u_x3831_ 1
     RHS c_u_x3832_ 1
     RHS c_u_x3833_ 1
     RHS c_u_x3834_ 1
     RHS c_u_x3835_ 1
     RHS c_u_x3836_ 1
     RHS c_u_x3837_ 1
     RHS c_u_x3838_ 1
     RHS c_u_x3839_ 1
     RHS c_u_x3840_ 1
     RHS c_u_x3841_ 1
     RHS c_u_x3842_ 1
     RHS c_u_x3843_ 1
     RHS c_u_x3844_ 1
     RHS c_u_x3845_ 1
     RHS c_u_x3846_ 1
     RHS c_u_x3847_ 1
     RHS c_u_x3848_ 1
     RHS c_u_x3849_ 1
     RHS c_u_x3850_ 1
     RHS c_u_x3851_ 1
     RHS c_u_x3852_ 1
     RHS c_u_x3853_ 1
     RHS c_u_x3854_ 1
     RHS c_u_x3855_ 1
     RHS c_u_x3856_ 1
     RHS c_u_x3857_ 1
     RHS c_u_x3858_ 1
     RHS c_u_x3859_ 1
     RHS c_u_x3860_ 1
     RHS c_u_x3861_ 1
     RHS c_u_x3862_ 1
     RHS c_u_x3863_ 1
     RHS c_u_x3864_ 1
     RHS c_u_x3865_ 1
     RHS c_u_x3866_ 1
     RHS c_u_x3867_ 1
     RHS c_u_x3868_ 1
     RHS c_u_x3869_ 1
     RHS c_u_x3870_ 1
     RHS c_u_x3871_ 1
     RHS c_u_x3872_ 1
     RHS c_u_x3873_ 1
     RHS c_u_x3874_ 1
     RHS c_u_x3875_ 1
     RHS c_u_x3876_ 1
     RHS c_u_x3877_ 1
     RHS c_u_x3878_ 1
     RHS c_u_x3879_ 1
     RHS c_u_x3880_ 1
     RHS c_u_x3881_ 1
     RHS c_u_x3882_ 1
     RHS c_u_x3883_ 1
     RHS c_u_x3884_ 1
     RHS c_u_x3885_ 1
     RHS c_u_x3886_ 1
     RHS c_u_x3887_ 1
     RHS c_u_x3888_ 1
     RHS c_u_x3889_ 1
     RHS c_u_x3890_ 1
     RHS c_u_x3891_ 1
     RHS c_u_x3892_ 1
     RHS c_u_x3893_ 1
     RHS c_u_x3894_ 1
     RHS c_u_x3895_ 1
     RHS c_u_x3896_ 1
     RHS c_u_x3897_ 1
     RHS c_u_x3898_ 1
     RHS c_u_x3899_ 1
     RHS c_u_x3900_ 1
     RHS c_u_x3901_ 1
     RHS c_u_x3902_ 1
     RHS c_u_x3903_ 1
     RHS c_u_x3904_ 1
     RHS c_u_x3905_ 1
     RHS c_u_x3906_ 1
     RHS c_u_x3907_ 1
     RHS c_u_x3908_ 1
     RHS c_u_x3909_ 1
     RHS c_u_x3910_ 1
     RHS c_u_x3911_ 1
     RHS c_u_x3912_ 1
     RHS c_u_x3913_ 1
     RHS c_u_x3914_ 1
     RHS c_u_x3915_ 1
     RHS c_u_x3916_ 1
     RHS c_u_x3917_ 1
     RHS c_u_x3918_ 1
     RHS c_u_x3919_ 1
     RHS c_u_x3920_ 1
     RHS c_u_x3921_ 1
     RHS c_u_x3922_ 1
     RHS c_u_x3923_ 1
     RHS c_u_x3924_ 1
     RHS c_u_x3925_ 1
     RHS c_u_x3926_ 1
     RHS c_u_x3927_ 1
     RHS c_u_x3928_ 1
     RHS c_u_x3929_ 1
     RHS c_u_x3930_ 1
     RHS c_u_x3931_ 1
     RHS c_u_x3932_ 1
     RHS c_u_x3933_ 1
     RHS c_u_x3934_ 1
     RHS c_u_x3935_ 1
     RHS c_u_x3936_ 1
     RHS c_u_x3937_ 1
     RHS c_u_x3938_ 1
     RHS c_u_x3939_ 1
     RHS c_u_x3940_ 1
     RHS c_u_x3941_ 1
     RHS c_u_x3942_ 1
     RHS c_u_x3943_ 1
     RHS c_u_x3944_ 1
     RHS c_u_x3945_ 1
     RHS c_u_x3946_ 1
     RHS c_u_x3947_ 1
     RHS c_u_x3948_ 1
     RHS c_u_x3949_ 1
     RHS c_u_x3950_ 1
     RHS c_u_x3951_ 1
     RHS c_u_x3952_ 1
     RHS c_u_x3953_ 1
     RHS c_u_x3954_ 1
     RHS c_u_x3955_ 1
     RHS c_u_x3956_ 1
     RHS c_u_x3957_ 1
     RHS c_u_x3958_ 1
     RHS c_u_x3959_ 1
     RHS c_u_x3960_ 1
     RHS c_u_x3961_ 1
     RHS c_u_x3962_ 1
     RHS c_u_x3963_ 1
     RHS c_u_x3964_ 1
     RHS c_u_x3965_ 1
     RHS c_u_x3966_ 1
     RHS c_u_x3967_ 1
     RHS c_u_x3968_ 1
     RHS c_u_x3969_ 1
     RHS c_u_x3970_ 1
     RHS c_u_x3971_ 1
     RHS c_u_x3972_ 1
     RHS c_u_x3973_ 1
     RHS c_u_x3974_ 1
     RHS c_u_x3975_ 1
     RHS c_u_x3976_ 1
     RHS c_u_x3977_ 1
     RHS c_u_x3978_ 1
     RHS c_u_x3979_ 1
     RHS c_u_x3980_ 1
     RHS c_u_x3981_ 1
     RHS c_u_x3982_ 1
     RHS c_u_x3983_ 1
     RHS c_u_x3984_ 1
     RHS c_u_x3985_ 1
     RHS c_u_x3986_ 1
     RHS c_u_x3987_ 1
     RHS c_u_x3988_ 1
     RHS c_u_x3989_ 1
     RHS c_u_x3990_ 1
     RHS c_u_x3991_ 1
     RHS c_u_x3992_ 1
     RHS c_u_x3993_ 1
     RHS c_u_x3994_ 1
     RHS c_u_x3995_ 1
     RHS c_u_x3996_ 1
     RHS c_u_x3997_ 1
     RHS c_u_x3998_ 1
     RHS c_u_x3999_ 1
     RHS c_u_x4000_ 1
     RHS c_u_x4001_ 1
     RHS c_u_x4002_ 1
     RHS c_u_x4003_ 1
     RHS c_u_x4004_ 1
     RHS c_u_x4005_ 1
     RHS c_u_x4006_ 1
     RHS c_u_x4007_ 1
     RHS c_u_x4008_ 1
     RHS c_u_x4009_ 1
     RHS c_u_x4010_ 1
     RHS c_u_x4011_ 1
     RHS c_u_x4012_ 1
     RHS c_u_x4013_ 1
     RHS c_u_x4014_ 1
     RHS c_u_x4015_ 1
     RHS c_u_x4016_ 1
     RHS c_u_x4017_ 1
     RHS c_u_x4018_ 1
     RHS c_u_x4019_ 1
     RHS c_u_x4020_ 1
     RHS c_u_x4021_ 1
     RHS c_u_x4022_ 1
     RHS c_u_x4023_ 1
     RHS c_u_x4024_ 1
     RHS c_u_x4025_ 1
     RHS c_u_x4026_ 1
     RHS c_u_x4027_ 1
     RHS c_u_x4028_ 1
     RHS c_u_x4029_ 1
     RHS c_u_x4030_ 1
     RHS c_u_x4031_ 1
     RHS c_u_x4032_ 1
     RHS c_u_x4033_ 1
     RHS c_u_x4034_ 1
     RHS c_u_x4035_ 1
     RHS c_u_x4036_ 1
     RHS c_u_x4037_ 1
     RHS c_u_x4038_ 1
     RHS c_u_x4039_ 1
     RHS c_u_x4040_ 1
     RHS c_u_x4041_ 1
     RHS c_u_x4042_ 1
     RHS c_u_x4043_ 1
     RHS c_u_x4044_ 1
     RHS c_u_x4045_ 1
     RHS c_u_x4046_ 1
     RHS c_u_x4047_ 1
     RHS c_u_x4048_ 1
     RHS c_u_x4049_ 1
     RHS c_u_x4050_ 1
     RHS c_u_x4051_ 1
     RHS c_u_x4052_ 1
     RHS c_u_x4053_ 1
     RHS c_u_x4054_ 1
     RHS c_u_x4055_ 1
     RHS c_u_x4056_ 1
     RHS c_u_x4057_ 1
     RHS c_u_x4058_ 1
BOUNDS
 BV BOUND x1
 BV BOUND x2
 BV BOUND x3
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
 BV BOUND x542
 BV BOUND x543
 BV BOUND x544
 BV BOUND x547
 BV BOUND x548
 BV BOUND x549
 BV BOUND x552
 BV BOUND x553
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
 LO BOUND x1250 0
 UP BOUND x1250 1
 LO BOUND x1251 0
 UP BOUND x1251 1
 LO BOUND x1252 0
 UP BOUND x1252 1
 LO BOUND x1253 0
 UP BOUND x1253 1
 LO BOUND x1254 0
 UP BOUND x1254 1
 LO BOUND x1255 0
 UP BOUND x1255 1
 LO BOUND x1256 0
 UP BOUND x1256 1
 LO BOUND x1257 0
 UP BOUND x1257 1
 LO BOUND x1258 0
 UP BOUND x1258 1
 LO BOUND x1259 0
 UP BOUND x1259 1
 LO BOUND x1260 0
 UP BOUND x1260 1
 LO BOUND x1261 0
 UP BOUND x1261 1
 LO BOUND x1262 0
 UP BOUND x1262 1
 LO BOUND x1263 0
 UP BOUND x1263 1
 LO BOUND x1264 0
 UP BOUND x1264 1
 LO BOUND x1265 0
 UP BOUND x1265 1
 LO BOUND x1266 0
 UP BOUND x1266 1
 LO BOUND x1267 0
 UP BOUND x1267 1
 LO BOUND x1268 0
 UP BOUND x1268 1
 LO BOUND x1269 0
 UP BOUND x1269 1
 LO BOUND x1270 0
 UP BOUND x1270 1
 LO BOUND x1271 0
 UP BOUND x1271 1
 LO BOUND x1272 0
 UP BOUND x1272 1
 LO BOUND x1273 0
 UP BOUND x1273 1
 LO BOUND x1274 0
 UP BOUND x1274 1
 LO BOUND x1275 0
 UP BOUND x1275 1
 LO BOUND x1276 0
 UP BOUND x1276 1
 LO BOUND x1277 0
 UP BOUND x1277 1
 LO BOUND x1278 0
 UP BOUND x1278 1
 LO BOUND x1279 0
 UP BOUND x1279 1
 LO BOUND x1280 0
 UP BOUND x1280 1
 LO BOUND x1281 0
 UP BOUND x1281 1
 LO BOUND x1282 0
 UP BOUND x1282 1
 LO BOUND x1283 0
 UP BOUND x1283 1
 LO BOUND x1284 0
 UP BOUND x1284 1
 LO BOUND x1285 0
 UP BOUND x1285 1
 LO BOUND x1286 0
 UP BOUND x1286 1
 LO BOUND x1287 0
 UP BOUND x1287 1
 LO BOUND x1288 0
 UP BOUND x1288 1
 LO BOUND x1289 0
 UP BOUND x1289 1
 LO BOUND x1290 0
 UP BOUND x1290 1
 LO BOUND x1291 0
 UP BOUND x1291 1
 LO BOUND x1292 0
 UP BOUND x1292 1
 LO BOUND x1293 0
 UP BOUND x1293 1
 LO BOUND x1294 0
 UP BOUND x1294 1
 LO BOUND x1295 0
 UP BOUND x1295 1
 LO BOUND x1296 0
 UP BOUND x1296 1
 LO BOUND x1297 0
 UP BOUND x1297 1
 LO BOUND x1298 0
 UP BOUND x1298 1
 LO BOUND x1299 0
 UP BOUND x1299 1
 LO BOUND x1300 0
 UP BOUND x1300 1
 LO BOUND x1301 0
 UP BOUND x1301 1
 LO BOUND x1302 0
 UP BOUND x1302 1
 LO BOUND x1303 0
 UP BOUND x1303 1
 LO BOUND x1304 0
 UP BOUND x1304 1
 LO BOUND x1305 0
 UP BOUND x1305 1
 LO BOUND x1306 0
 UP BOUND x1306 1
 LO BOUND x1307 0
 UP BOUND x1307 1
 LO BOUND x1308 0
 UP BOUND x1308 1
 LO BOUND x1309 0
 UP BOUND x1309 1
 LO BOUND x1310 0
 UP BOUND x1310 1
 LO BOUND x1311 0
 UP BOUND x1311 1
 LO BOUND x1312 0
 UP BOUND x1312 1
 LO BOUND x1313 0
 UP BOUND x1313 1
 LO BOUND x1314 0
 UP BOUND x1314 1
 LO BOUND x1315 0
 UP BOUND x1315 1
 LO BOUND x1316 0
 UP BOUND x1316 1
 LO BOUND x1317 0
 UP BOUND x1317 1
 LO BOUND x1318 0
 UP BOUND x1318 1
 LO BOUND x1319 0
 UP BOUND x1319 1
 LO BOUND x1320 0
 UP BOUND x1320 1
 LO BOUND x1321 0
 UP BOUND x1321 1
 LO BOUND x1322 0
 UP BOUND x1322 1
 LO BOUND x1323 0
 UP BOUND x1323 1
 LO BOUND x1324 0
 UP BOUND x1324 1
 LO BOUND x1325 0
 UP BOUND x1325 1
 LO BOUND x1326 0
 UP BOUND x1326 1
 LO BOUND x1327 0
 UP BOUND x1327 1
 LO BOUND x1328 0
 UP BOUND x1328 1
 LO BOUND x1329 0
 UP BOUND x1329 1
 LO BOUND x1330 0
 UP BOUND x1330 1
 LO BOUND x1331 0
 UP BOUND x1331 1
 LO BOUND x1332 0
 UP BOUND x1332 1
 LO BOUND x1333 0
 UP BOUND x1333 1
 LO BOUND x1334 0
 UP BOUND x1334 1
 LO BOUND x1335 0
 UP BOUND x1335 1
 LO BOUND x1336 0
 UP BOUND x1336 1
 LO BOUND x1337 0
 UP BOUND x1337 1
 LO BOUND x1338 0
 UP BOUND x1338 1
 LO BOUND x1339 0
 UP BOUND x1339 1
 LO BOUND x1340 0
 UP BOUND x1340 1
 LO BOUND x1341 0
 UP BOUND x1341 1
 LO BOUND x1342 0
 UP BOUND x1342 1
 LO BOUND x1343 0
 UP BOUND x1343 1
 LO BOUND x1344 0
 UP BOUND x1344 1
 LO BOUND x1345 0
 UP BOUND x1345 1
 LO BOUND x1346 0
 UP BOUND x1346 1
 LO BOUND x1347 0
 UP BOUND x1347 1
 LO BOUND x1348 0
 UP BOUND x1348 1
 LO BOUND x1349 0
 UP BOUND x1349 1
 LO BOUND x1350 0
 UP BOUND x1350 1
 LO BOUND x1351 0
 UP BOUND x1351 1
 LO BOUND x1352 0
 UP BOUND x1352 1
 LO BOUND x1353 0
 UP BOUND x1353 1
 LO BOUND x1354 0
 UP BOUND x1354 1
 LO BOUND x1355 0
 UP BOUND x1355 1
 LO BOUND x1356 0
 UP BOUND x1356 1
 LO BOUND x1357 0
 UP BOUND x1357 1
 LO BOUND x1358 0
 UP BOUND x1358 1
 LO BOUND x1359 0
 UP BOUND x1359 1
 LO BOUND x1360 0
 UP BOUND x1360 1
 LO BOUND x1361 0
 UP BOUND x1361 1
 LO BOUND x1362 0
 UP BOUND x1362 1
 LO BOUND x1363 0
 UP BOUND x1363 1
 LO BOUND x1364 0
 UP BOUND x1364 1
 LO BOUND x1365 0
 UP BOUND x1365 1
 LO BOUND x1366 0
 UP BOUND x1366 1
 LO BOUND x1367 0
 UP BOUND x1367 1
 LO BOUND x1368 0
 UP BOUND x1368 1
 LO BOUND x1369 0
 UP BOUND x1369 1
 LO BOUND x1370 0
 UP BOUND x1370 1
 LO BOUND x1371 0
 UP BOUND x1371 1
 LO BOUND x1372 0
 UP BOUND x1372 1
 LO BOUND x1373 0
 UP BOUND x1373 1
 LO BOUND x1374 0
 UP BOUND x1374 1
 LO BOUND x1375 0
 UP BOUND x1375 1
 LO BOUND x1376 0
 UP BOUND x1376 1
 LO BOUND x1377 0
 UP BOUND x1377 1
 LO BOUND x1378 0
 UP BOUND x1378 1
 LO BOUND x1379 0
 UP BOUND x1379 1
 LO BOUND x1380 0
 UP BOUND x1380 1
 LO BOUND x1381 0
 UP BOUND x1381 1
 LO BOUND x1382 0
 UP BOUND x1382 1
 LO BOUND x1383 0
 UP BOUND x1383 1
 LO BOUND x1384 0
 UP BOUND x1384 1
 LO BOUND x1385 0
 UP BOUND x1385 1
 LO BOUND x1386 0
 UP BOUND x1386 1
 LO BOUND x1387 0
 UP BOUND x1387 1
 LO BOUND x1388 0
 UP BOUND x1388 1
 LO BOUND x1389 0
 UP BOUND x1389 1
 LO BOUND x1390 0
 UP BOUND x1390 1
 LO BOUND x1391 0
 UP BOUND x1391 1
 LO BOUND x1392 0
 UP BOUND x1392 1
 LO BOUND x1393 0
 UP BOUND x1393 1
 LO BOUND x1394 0
 UP BOUND x1394 1
 LO BOUND x1395 0
 UP BOUND x1395 1
 LO BOUND x1396 0
 UP BOUND x1396 1
 LO BOUND x1397 0
 UP BOUND x1397 1
 LO BOUND x1398 0
 UP BOUND x1398 1
 LO BOUND x1399 0
 UP BOUND x1399 1
 LO BOUND x1400 0
 UP BOUND x1400 1
 LO BOUND x1401 0
 UP BOUND x1401 1
 LO BOUND x1402 0
 UP BOUND x1402 1
 LO BOUND x1403 0
 UP BOUND x1403 1
 LO BOUND x1404 0
 UP BOUND x1404 1
 LO BOUND x1405 0
 UP BOUND x1405 1
 LO BOUND x1406 0
 UP BOUND x1406 1
 LO BOUND x1407 0
 UP BOUND x1407 1
 LO BOUND x1408 0
 UP BOUND x1408 1
 LO BOUND x1409 0
 UP BOUND x1409 1
 LO BOUND x1410 0
 UP BOUND x1410 1
 LO BOUND x1411 0
 UP BOUND x1411 1
 LO BOUND x1412 0
 UP BOUND x1412 1
 LO BOUND x1413 0
 UP BOUND x1413 1
 LO BOUND x1414 0
 UP BOUND x1414 1
 LO BOUND x1415 0
 UP BOUND x1415 1
 LO BOUND x1416 0
 UP BOUND x1416 1
 LO BOUND x1417 0
 UP BOUND x1417 1
 LO BOUND x1418 0
 UP BOUND x1418 1
 LO BOUND x1419 0
 UP BOUND x1419 1
 LO BOUND x1420 0
 UP BOUND x1420 1
 LO BOUND x1421 0
 UP BOUND x1421 1
 LO BOUND x1422 0
 UP BOUND x1422 1
 LO BOUND x1423 0
 UP BOUND x1423 1
 LO BOUND x1424 0
 UP BOUND x1424 1
 LO BOUND x1425 0
 UP BOUND x1425 1
 LO BOUND x1426 0
 UP BOUND x1426 1
 LO BOUND x1427 0
 UP BOUND x1427 1
 LO BOUND x1428 0
 UP BOUND x1428 1
 LO BOUND x1429 0
 UP BOUND x1429 1
 LO BOUND x1430 0
 UP BOUND x1430 1
 LO BOUND x1431 0
 UP BOUND x1431 1
 LO BOUND x1432 0
 UP BOUND x1432 1
 LO BOUND x1433 0
 UP BOUND x1433 1
 LO BOUND x1434 0
 UP BOUND x1434 1
 LO BOUND x1435 0
 UP BOUND x1435 1
 LO BOUND x1436 0
 UP BOUND x1436 1
 LO BOUND x1437 0
 UP BOUND x1437 1
 LO BOUND x1438 0
 UP BOUND x1438 1
 LO BOUND x1439 0
 UP BOUND x1439 1
 LO BOUND x1440 0
 UP BOUND x1440 1
 LO BOUND x1441 0
 UP BOUND x1441 1
 LO BOUND x1442 0
 UP BOUND x1442 1
 LO BOUND x1443 0
 UP BOUND x1443 1
 LO BOUND x1444 0
 UP BOUND x1444 1
 LO BOUND x1445 0
 UP BOUND x1445 1
 LO BOUND x1446 0
 UP BOUND x1446 1
 LO BOUND x1447 0
 UP BOUND x1447 1
 LO BOUND x1448 0
 UP BOUND x1448 1
 LO BOUND x1449 0
 UP BOUND x1449 1
 LO BOUND x1450 0
 UP BOUND x1450 1
 LO BOUND x1451 0
 UP BOUND x1451 1
 LO BOUND x1452 0
 UP BOUND x1452 1
 LO BOUND x1453 0
 UP BOUND x1453 1
 LO BOUND x1454 0
 UP BOUND x1454 1
 LO BOUND x1455 0
 UP BOUND x1455 1
 LO BOUND x1456 0
 UP BOUND x1456 1
 LO BOUND x1457 0
 UP BOUND x1457 1
 LO BOUND x1458 0
 UP BOUND x1458 1
 LO BOUND x1459 0
 UP BOUND x1459 1
 LO BOUND x1460 0
 UP BOUND x1460 1
 LO BOUND x1461 0
 UP BOUND x1461 1
 LO BOUND x1462 0
 UP BOUND x1462 1
 LO BOUND x1463 0
 UP BOUND x1463 1
 LO BOUND x1464 0
 UP BOUND x1464 1
 LO BOUND x1465 0
 UP BOUND x1465 1
 LO BOUND x1466 0
 UP BOUND x1466 1
 LO BOUND x1467 0
 UP BOUND x1467 1
 LO BOUND x1468 0
 UP BOUND x1468 1
 LO BOUND x1469 0
 UP BOUND x1469 1
 LO BOUND x1470 0
 UP BOUND x1470 1
 LO BOUND x1471 0
 UP BOUND x1471 1
 LO BOUND x1472 0
 UP BOUND x1472 1
 LO BOUND x1473 0
 UP BOUND x1473 1
 LO BOUND x1474 0
 UP BOUND x1474 1
 LO BOUND x1475 0
 UP BOUND x1475 1
 LO BOUND x1476 0
 UP BOUND x1476 1
 LO BOUND x1477 0
 UP BOUND x1477 1
 LO BOUND x1478 0
 UP BOUND x1478 1
 LO BOUND x1479 0
 UP BOUND x1479 1
 LO BOUND x1480 0
 UP BOUND x1480 1
 LO BOUND x1481 0
 UP BOUND x1481 1
 LO BOUND x1482 0
 UP BOUND x1482 1
 LO BOUND x1483 0
 UP BOUND x1483 1
 LO BOUND x1484 0
 UP BOUND x1484 1
 LO BOUND x1485 0
 UP BOUND x1485 1
 LO BOUND x1486 0
 UP BOUND x1486 1
 LO BOUND x1487 0
 UP BOUND x1487 1
 LO BOUND x1488 0
 UP BOUND x1488 1
 LO BOUND x1489 0
 UP BOUND x1489 1
 LO BOUND x1490 0
 UP BOUND x1490 1
 LO BOUND x1491 0
 UP BOUND x1491 1
 LO BOUND x1492 0
 UP BOUND x1492 1
 LO BOUND x1493 0
 UP BOUND x1493 1
 LO BOUND x1494 0
 UP BOUND x1494 1
 LO BOUND x1495 0
 UP BOUND x1495 1
 LO BOUND x1496 0
 UP BOUND x1496 1
 LO BOUND x1497 0
 UP BOUND x1497 1
 LO BOUND x1498 0
 UP BOUND x1498 1
 LO BOUND x1499 0
 UP BOUND x1499 1
 LO BOUND x1500 0
 UP BOUND x1500 1
 LO BOUND x1501 0
 UP BOUND x1501 1
 LO BOUND x1502 0
 UP BOUND x1502 1
 LO BOUND x1503 0
 UP BOUND x1503 1
 LO BOUND x1504 0
 UP BOUND x1504 1
 LO BOUND x1505 0
 UP BOUND x1505 1
 LO BOUND x1506 0
 UP BOUND x1506 1
 LO BOUND x1507 0
 UP BOUND x1507 1
 LO BOUND x1508 0
 UP BOUND x1508 1
 LO BOUND x1509 0
 UP BOUND x1509 1
 LO BOUND x1510 0
 UP BOUND x1510 1
 LO BOUND x1511 0
 UP BOUND x1511 1
 LO BOUND x1512 0
 UP BOUND x1512 1
 LO BOUND x1513 0
 UP BOUND x1513 1
 LO BOUND x1514 0
 UP BOUND x1514 1
 LO BOUND x1515 0
 UP BOUND x1515 1
 LO BOUND x1516 0
 UP BOUND x1516 1
 LO BOUND x1517 0
 UP BOUND x1517 1
 LO BOUND x1518 0
 UP BOUND x1518 1
 LO BOUND x1519 0
 UP BOUND x1519 1
 LO BOUND x1520 0
 UP BOUND x1520 1
 LO BOUND x1521 0
 UP BOUND x1521 1
 LO BOUND x1522 0
 UP BOUND x1522 1
 LO BOUND x1523 0
 UP BOUND x1523 1
 LO BOUND x1524 0
 UP BOUND x1524 1
 LO BOUND x1525 0
 UP BOUND x1525 1
 LO BOUND x1526 0
 UP BOUND x1526 1
 LO BOUND x1527 0
 UP BOUND x1527 1
 LO BOUND x1528 0
 UP BOUND x1528 1
 LO BOUND x1529 0
 UP BOUND x1529 1
 LO BOUND x1530 0
 UP BOUND x1530 1
 LO BOUND x1531 0
 UP BOUND x1531 1
 LO BOUND x1532 0
 UP BOUND x1532 1
 LO BOUND x1533 0
 UP BOUND x1533 1
 LO BOUND x1534 0
 UP BOUND x1534 1
 LO BOUND x1535 0
 UP BOUND x1535 1
 LO BOUND x1536 0
 UP BOUND x1536 1
 LO BOUND x1537 0
 UP BOUND x1537 1
 LO BOUND x1538 0
 UP BOUND x1538 1
 LO BOUND x1539 0
 UP BOUND x1539 1
 LO BOUND x1540 0
 UP BOUND x1540 1
 LO BOUND x1541 0
 UP BOUND x1541 1
 LO BOUND x1542 0
 UP BOUND x1542 1
 LO BOUND x1543 0
 UP BOUND x1543 1
 LO BOUND x1544 0
 UP BOUND x1544 1
 LO BOUND x1545 0
 UP BOUND x1545 1
 LO BOUND x1546 0
 UP BOUND x1546 1
 LO BOUND x1547 0
 UP BOUND x1547 1
 LO BOUND x1548 0
 UP BOUND x1548 1
 LO BOUND x1549 0
 UP BOUND x1549 1
 LO BOUND x1550 0
 UP BOUND x1550 1
 LO BOUND x1551 0
 UP BOUND x1551 1
 LO BOUND x1552 0
 UP BOUND x1552 1
 LO BOUND x1553 0
 UP BOUND x1553 1
 LO BOUND x1554 0
 UP BOUND x1554 1
 LO BOUND x1555 0
 UP BOUND x1555 1
 LO BOUND x1556 0
 UP BOUND x1556 1
 LO BOUND x1557 0
 UP BOUND x1557 1
 LO BOUND x1558 0
 UP BOUND x1558 1
 LO BOUND x1559 0
 UP BOUND x1559 1
 LO BOUND x1560 0
 UP BOUND x1560 1
 LO BOUND x1561 0
 UP BOUND x1561 1
 LO BOUND x1562 0
 UP BOUND x1562 1
 LO BOUND x1563 0
 UP BOUND x1563 1
 LO BOUND x1564 0
 UP BOUND x1564 1
 LO BOUND x1565 0
 UP BOUND x1565 1
 LO BOUND x1566 0
 UP BOUND x1566 1
 LO BOUND x1567 0
 UP BOUND x1567 1
 LO BOUND x1568 0
 UP BOUND x1568 1
 LO BOUND x1569 0
 UP BOUND x1569 1
 LO BOUND x1570 0
 UP BOUND x1570 1
 LO BOUND x1571 0
 UP BOUND x1571 1
 LO BOUND x1572 0
 UP BOUND x1572 1
 LO BOUND x1573 0
 UP BOUND x1573 1
 LO BOUND x1574 0
 UP BOUND x1574 1
 LO BOUND x1575 0
 UP BOUND x1575 1
 LO BOUND x1576 0
 UP BOUND x1576 1
 LO BOUND x1577 0
 UP BOUND x1577 1
 LO BOUND x1578 0
 UP BOUND x1578 1
 LO BOUND x1579 0
 UP BOUND x1579 1
 LO BOUND x1580 0
 UP BOUND x1580 1
 LO BOUND x1581 0
 UP BOUND x1581 1
 LO BOUND x1582 0
 UP BOUND x1582 1
 LO BOUND x1583 0
 UP BOUND x1583 1
 LO BOUND x1584 0
 UP BOUND x1584 1
 LO BOUND x1585 0
 UP BOUND x1585 1
 LO BOUND x1586 0
 UP BOUND x1586 1
 LO BOUND x1587 0
 UP BOUND x1587 1
 LO BOUND x1588 0
 UP BOUND x1588 1
 LO BOUND x1589 0
 UP BOUND x1589 1
 LO BOUND x1590 0
 UP BOUND x1590 1
 LO BOUND x1591 0
 UP BOUND x1591 1
 LO BOUND x1592 0
 UP BOUND x1592 1
 LO BOUND x1593 0
 UP BOUND x1593 1
 LO BOUND x1594 0
 UP BOUND x1594 1
 LO BOUND x1595 0
 UP BOUND x1595 1
 LO BOUND x1596 0
 UP BOUND x1596 1
 LO BOUND x1597 0
 UP BOUND x1597 1
 LO BOUND x1598 0
 UP BOUND x1598 1
 LO BOUND x1599 0
 UP BOUND x1599 1
 LO BOUND x1600 0
 UP BOUND x1600 1
 LO BOUND x1601 0
 UP BOUND x1601 1
 LO BOUND x1602 0
 UP BOUND x1602 1
 LO BOUND x1603 0
 UP BOUND x1603 1
 LO BOUND x1604 0
 UP BOUND x1604 1
 LO BOUND x1605 0
 UP BOUND x1605 1
 LO BOUND x1606 0
 UP BOUND x1606 1
 LO BOUND x1607 0
 UP BOUND x1607 1
 LO BOUND x1608 0
 UP BOUND x1608 1
 LO BOUND x1609 0
 UP BOUND x1609 1
 LO BOUND x1610 0
 UP BOUND x1610 1
 LO BOUND x1611 0
 UP BOUND x1611 1
 LO BOUND x1612 0
 UP BOUND x1612 1
 LO BOUND x1613 0
 UP BOUND x1613 1
 LO BOUND x1614 0
 UP BOUND x1614 1
 LO BOUND x1615 0
 UP BOUND x1615 1
 LO BOUND x1616 0
 UP BOUND x1616 1
 LO BOUND x1617 0
 UP BOUND x1617 1
 LO BOUND x1618 0
 UP BOUND x1618 1
 LO BOUND x1619 0
 UP BOUND x1619 1
 LO BOUND x1620 0
 UP BOUND x1620 1
 LO BOUND x1621 0
 UP BOUND x1621 1
 LO BOUND x1622 0
 UP BOUND x1622 1
 LO BOUND x1623 0
 UP BOUND x1623 1
 LO BOUND x1624 0
 UP BOUND x1624 1
 LO BOUND x1625 0
 UP BOUND x1625 1
 LO BOUND x1626 0
 UP BOUND x1626 1
 LO BOUND x1627 0
 UP BOUND x1627 1
 LO BOUND x1628 0
 UP BOUND x1628 1
 LO BOUND x1629 0
 UP BOUND x1629 1
 LO BOUND x1630 0
 UP BOUND x1630 1
 LO BOUND x1631 0
 UP BOUND x1631 1
 LO BOUND x1632 0
 UP BOUND x1632 1
 LO BOUND x1633 0
 UP BOUND x1633 1
 LO BOUND x1634 0
 UP BOUND x1634 1
 LO BOUND x1635 0
 UP BOUND x1635 1
 LO BOUND x1636 0
 UP BOUND x1636 1
 LO BOUND x1637 0
 UP BOUND x1637 1
 LO BOUND x1638 0
 UP BOUND x1638 1
 LO BOUND x1639 0
 UP BOUND x1639 1
 LO BOUND x1640 0
 UP BOUND x1640 1
 LO BOUND x1641 0
 UP BOUND x1641 1
 LO BOUND x1642 0
 UP BOUND x1642 1
 LO BOUND x1643 0
 UP BOUND x1643 1
 LO BOUND x1644 0
 UP BOUND x1644 1
 LO BOUND x1645 0
 UP BOUND x1645 1
 LO BOUND x1646 0
 UP BOUND x1646 1
 LO BOUND x1647 0
 UP BOUND x1647 1
 LO BOUND x1648 0
 UP BOUND x1648 1
 LO BOUND x1649 0
 UP BOUND x1649 1
 LO BOUND x1650 0
 UP BOUND x1650 1
 LO BOUND x1651 0
 UP BOUND x1651 1
 LO BOUND x1652 0
 UP BOUND x1652 1
 LO BOUND x1653 0
 UP BOUND x1653 1
 LO BOUND x1654 0
 UP BOUND x1654 1
 LO BOUND x1655 0
 UP BOUND x1655 1
 LO BOUND x1656 0
 UP BOUND x1656 1
 LO BOUND x1657 0
 UP BOUND x1657 1
 LO BOUND x1658 0
 UP BOUND x1658 1
 LO BOUND x1659 0
 UP BOUND x1659 1
 LO BOUND x1660 0
 UP BOUND x1660 1
 LO BOUND x1661 0
 UP BOUND x1661 1
 LO BOUND x1662 0
 UP BOUND x1662 1
 LO BOUND x1663 0
 UP BOUND x1663 1
 LO BOUND x1664 0
 UP BOUND x1664 1
 LO BOUND x1665 0
 UP BOUND x1665 1
 LO BOUND x1666 0
 UP BOUND x1666 1
 LO BOUND x1667 0
 UP BOUND x1667 1
 LO BOUND x1668 0
 UP BOUND x1668 1
 LO BOUND x1669 0
 UP BOUND x1669 1
 LO BOUND x1670 0
 UP BOUND x1670 1
 LO BOUND x1671 0
 UP BOUND x1671 1
 LO BOUND x1672 0
 UP BOUND x1672 1
 LO BOUND x1673 0
 UP BOUND x1673 1
 LO BOUND x1674 0
 UP BOUND x1674 1
 LO BOUND x1675 0
 UP BOUND x1675 1
 LO BOUND x1676 0
 UP BOUND x1676 1
 LO BOUND x1677 0
 UP BOUND x1677 1
 LO BOUND x1678 0
 UP BOUND x1678 1
 LO BOUND x1679 0
 UP BOUND x1679 1
 LO BOUND x1680 0
 UP BOUND x1680 1
 LO BOUND x1681 0
 UP BOUND x1681 1
 LO BOUND x1682 0
 UP BOUND x1682 1
 LO BOUND x1683 0
 UP BOUND x1683 1
 LO BOUND x1684 0
 UP BOUND x1684 1
 LO BOUND x1685 0
 UP BOUND x1685 1
 LO BOUND x1686 0
 UP BOUND x1686 1
 LO BOUND x1687 0
 UP BOUND x1687 1
 LO BOUND x1688 0
 UP BOUND x1688 1
 LO BOUND x1689 0
 UP BOUND x1689 1
 LO BOUND x1690 0
 UP BOUND x1690 1
 LO BOUND x1691 0
 UP BOUND x1691 1
 LO BOUND x1692 0
 UP BOUND x1692 1
 LO BOUND x1693 0
 UP BOUND x1693 1
 LO BOUND x1694 0
 UP BOUND x1694 1
 LO BOUND x1695 0
 UP BOUND x1695 1
 LO BOUND x1696 0
 UP BOUND x1696 1
 LO BOUND x1697 0
 UP BOUND x1697 1
 LO BOUND x1698 0
 UP BOUND x1698 1
 LO BOUND x1699 0
 UP BOUND x1699 1
 LO BOUND x1700 0
 UP BOUND x1700 1
 LO BOUND x1701 0
 UP BOUND x1701 1
 LO BOUND x1702 0
 UP BOUND x1702 1
 LO BOUND x1703 0
 UP BOUND x1703 1
 LO BOUND x1704 0
 UP BOUND x1704 1
 LO BOUND x1705 0
 UP BOUND x1705 1
 LO BOUND x1706 0
 UP BOUND x1706 1
 LO BOUND x1707 0
 UP BOUND x1707 1
 LO BOUND x1708 0
 UP BOUND x1708 1
 LO BOUND x1709 0
 UP BOUND x1709 1
 LO BOUND x1710 0
 UP BOUND x1710 1
 LO BOUND x1711 0
 UP BOUND x1711 1
 LO BOUND x1712 0
 UP BOUND x1712 1
 LO BOUND x1713 0
 UP BOUND x1713 1
 LO BOUND x1714 0
 UP BOUND x1714 1
 LO BOUND x1715 0
 UP BOUND x1715 1
 LO BOUND x1716 0
 UP BOUND x1716 1
 LO BOUND x1717 0
 UP BOUND x1717 1
 LO BOUND x1718 0
 UP BOUND x1718 1
 LO BOUND x1719 0
 UP BOUND x1719 1
 LO BOUND x1720 0
 UP BOUND x1720 1
 LO BOUND x1721 0
 UP BOUND x1721 1
 LO BOUND x1722 0
 UP BOUND x1722 1
 LO BOUND x1723 0
 UP BOUND x1723 1
 LO BOUND x1724 0
 UP BOUND x1724 1
 LO BOUND x1725 0
 UP BOUND x1725 1
 LO BOUND x1726 0
 UP BOUND x1726 1
 LO BOUND x1727 0
 UP BOUND x1727 1
 LO BOUND x1728 0
 UP BOUND x1728 1
 LO BOUND x1729 0
 UP BOUND x1729 1
 LO BOUND x1730 0
 UP BOUND x1730 1
 LO BOUND x1731 0
 UP BOUND x1731 1
 LO BOUND x1732 0
 UP BOUND x1732 1
 LO BOUND x1733 0
 UP BOUND x1733 1
 LO BOUND x1734 0
 UP BOUND x1734 1
 LO BOUND x1735 0
 UP BOUND x1735 1
 LO BOUND x1736 0
 UP BOUND x1736 1
 LO BOUND x1737 0
 UP BOUND x1737 1
 LO BOUND x1738 0
 UP BOUND x1738 1
 LO BOUND x1739 0
 UP BOUND x1739 1
 LO BOUND x1740 0
 UP BOUND x1740 1
 LO BOUND x1741 0
 UP BOUND x1741 1
 LO BOUND x1742 0
 UP BOUND x1742 1
 LO BOUND x1743 0
 UP BOUND x1743 1
 LO BOUND x1744 0
 UP BOUND x1744 1
 LO BOUND x1745 0
 UP BOUND x1745 1
 LO BOUND x1746 0
 UP BOUND x1746 1
 LO BOUND x1747 0
 UP BOUND x1747 1
 LO BOUND x1748 0
 UP BOUND x1748 1
 LO BOUND x1749 0
 UP BOUND x1749 1
 LO BOUND x1750 0
 UP BOUND x1750 1
 LO BOUND x1751 0
 UP BOUND x1751 1
 LO BOUND x1752 0
 UP BOUND x1752 1
 LO BOUND x1753 0
 UP BOUND x1753 1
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
ENDATA
