use lighting_core::light_model;

#[light_model]
mod m {
    /// Each `else if` whose condition needs statements of its own (here a
    /// block) opens one more WGSL block: 130 of them pass WGSL's limit of
    /// 127 nested blocks. The error names the condition where it is passed.
    pub fn chain(x: f32) -> f32 {
        if x > 0.0 {
            1.0
        } else if { let t = x * 0.0; t > 1.0 } {
            0.0
        } else if { let t = x * 1.0; t > 1.0 } {
            1.0
        } else if { let t = x * 2.0; t > 1.0 } {
            2.0
        } else if { let t = x * 3.0; t > 1.0 } {
            3.0
        } else if { let t = x * 4.0; t > 1.0 } {
            4.0
        } else if { let t = x * 5.0; t > 1.0 } {
            5.0
        } else if { let t = x * 6.0; t > 1.0 } {
            6.0
        } else if { let t = x * 7.0; t > 1.0 } {
            7.0
        } else if { let t = x * 8.0; t > 1.0 } {
            8.0
        } else if { let t = x * 9.0; t > 1.0 } {
            9.0
        } else if { let t = x * 10.0; t > 1.0 } {
            10.0
        } else if { let t = x * 11.0; t > 1.0 } {
            11.0
        } else if { let t = x * 12.0; t > 1.0 } {
            12.0
        } else if { let t = x * 13.0; t > 1.0 } {
            13.0
        } else if { let t = x * 14.0; t > 1.0 } {
            14.0
        } else if { let t = x * 15.0; t > 1.0 } {
            15.0
        } else if { let t = x * 16.0; t > 1.0 } {
            16.0
        } else if { let t = x * 17.0; t > 1.0 } {
            17.0
        } else if { let t = x * 18.0; t > 1.0 } {
            18.0
        } else if { let t = x * 19.0; t > 1.0 } {
            19.0
        } else if { let t = x * 20.0; t > 1.0 } {
            20.0
        } else if { let t = x * 21.0; t > 1.0 } {
            21.0
        } else if { let t = x * 22.0; t > 1.0 } {
            22.0
        } else if { let t = x * 23.0; t > 1.0 } {
            23.0
        } else if { let t = x * 24.0; t > 1.0 } {
            24.0
        } else if { let t = x * 25.0; t > 1.0 } {
            25.0
        } else if { let t = x * 26.0; t > 1.0 } {
            26.0
        } else if { let t = x * 27.0; t > 1.0 } {
            27.0
        } else if { let t = x * 28.0; t > 1.0 } {
            28.0
        } else if { let t = x * 29.0; t > 1.0 } {
            29.0
        } else if { let t = x * 30.0; t > 1.0 } {
            30.0
        } else if { let t = x * 31.0; t > 1.0 } {
            31.0
        } else if { let t = x * 32.0; t > 1.0 } {
            32.0
        } else if { let t = x * 33.0; t > 1.0 } {
            33.0
        } else if { let t = x * 34.0; t > 1.0 } {
            34.0
        } else if { let t = x * 35.0; t > 1.0 } {
            35.0
        } else if { let t = x * 36.0; t > 1.0 } {
            36.0
        } else if { let t = x * 37.0; t > 1.0 } {
            37.0
        } else if { let t = x * 38.0; t > 1.0 } {
            38.0
        } else if { let t = x * 39.0; t > 1.0 } {
            39.0
        } else if { let t = x * 40.0; t > 1.0 } {
            40.0
        } else if { let t = x * 41.0; t > 1.0 } {
            41.0
        } else if { let t = x * 42.0; t > 1.0 } {
            42.0
        } else if { let t = x * 43.0; t > 1.0 } {
            43.0
        } else if { let t = x * 44.0; t > 1.0 } {
            44.0
        } else if { let t = x * 45.0; t > 1.0 } {
            45.0
        } else if { let t = x * 46.0; t > 1.0 } {
            46.0
        } else if { let t = x * 47.0; t > 1.0 } {
            47.0
        } else if { let t = x * 48.0; t > 1.0 } {
            48.0
        } else if { let t = x * 49.0; t > 1.0 } {
            49.0
        } else if { let t = x * 50.0; t > 1.0 } {
            50.0
        } else if { let t = x * 51.0; t > 1.0 } {
            51.0
        } else if { let t = x * 52.0; t > 1.0 } {
            52.0
        } else if { let t = x * 53.0; t > 1.0 } {
            53.0
        } else if { let t = x * 54.0; t > 1.0 } {
            54.0
        } else if { let t = x * 55.0; t > 1.0 } {
            55.0
        } else if { let t = x * 56.0; t > 1.0 } {
            56.0
        } else if { let t = x * 57.0; t > 1.0 } {
            57.0
        } else if { let t = x * 58.0; t > 1.0 } {
            58.0
        } else if { let t = x * 59.0; t > 1.0 } {
            59.0
        } else if { let t = x * 60.0; t > 1.0 } {
            60.0
        } else if { let t = x * 61.0; t > 1.0 } {
            61.0
        } else if { let t = x * 62.0; t > 1.0 } {
            62.0
        } else if { let t = x * 63.0; t > 1.0 } {
            63.0
        } else if { let t = x * 64.0; t > 1.0 } {
            64.0
        } else if { let t = x * 65.0; t > 1.0 } {
            65.0
        } else if { let t = x * 66.0; t > 1.0 } {
            66.0
        } else if { let t = x * 67.0; t > 1.0 } {
            67.0
        } else if { let t = x * 68.0; t > 1.0 } {
            68.0
        } else if { let t = x * 69.0; t > 1.0 } {
            69.0
        } else if { let t = x * 70.0; t > 1.0 } {
            70.0
        } else if { let t = x * 71.0; t > 1.0 } {
            71.0
        } else if { let t = x * 72.0; t > 1.0 } {
            72.0
        } else if { let t = x * 73.0; t > 1.0 } {
            73.0
        } else if { let t = x * 74.0; t > 1.0 } {
            74.0
        } else if { let t = x * 75.0; t > 1.0 } {
            75.0
        } else if { let t = x * 76.0; t > 1.0 } {
            76.0
        } else if { let t = x * 77.0; t > 1.0 } {
            77.0
        } else if { let t = x * 78.0; t > 1.0 } {
            78.0
        } else if { let t = x * 79.0; t > 1.0 } {
            79.0
        } else if { let t = x * 80.0; t > 1.0 } {
            80.0
        } else if { let t = x * 81.0; t > 1.0 } {
            81.0
        } else if { let t = x * 82.0; t > 1.0 } {
            82.0
        } else if { let t = x * 83.0; t > 1.0 } {
            83.0
        } else if { let t = x * 84.0; t > 1.0 } {
            84.0
        } else if { let t = x * 85.0; t > 1.0 } {
            85.0
        } else if { let t = x * 86.0; t > 1.0 } {
            86.0
        } else if { let t = x * 87.0; t > 1.0 } {
            87.0
        } else if { let t = x * 88.0; t > 1.0 } {
            88.0
        } else if { let t = x * 89.0; t > 1.0 } {
            89.0
        } else if { let t = x * 90.0; t > 1.0 } {
            90.0
        } else if { let t = x * 91.0; t > 1.0 } {
            91.0
        } else if { let t = x * 92.0; t > 1.0 } {
            92.0
        } else if { let t = x * 93.0; t > 1.0 } {
            93.0
        } else if { let t = x * 94.0; t > 1.0 } {
            94.0
        } else if { let t = x * 95.0; t > 1.0 } {
            95.0
        } else if { let t = x * 96.0; t > 1.0 } {
            96.0
        } else if { let t = x * 97.0; t > 1.0 } {
            97.0
        } else if { let t = x * 98.0; t > 1.0 } {
            98.0
        } else if { let t = x * 99.0; t > 1.0 } {
            99.0
        } else if { let t = x * 100.0; t > 1.0 } {
            100.0
        } else if { let t = x * 101.0; t > 1.0 } {
            101.0
        } else if { let t = x * 102.0; t > 1.0 } {
            102.0
        } else if { let t = x * 103.0; t > 1.0 } {
            103.0
        } else if { let t = x * 104.0; t > 1.0 } {
            104.0
        } else if { let t = x * 105.0; t > 1.0 } {
            105.0
        } else if { let t = x * 106.0; t > 1.0 } {
            106.0
        } else if { let t = x * 107.0; t > 1.0 } {
            107.0
        } else if { let t = x * 108.0; t > 1.0 } {
            108.0
        } else if { let t = x * 109.0; t > 1.0 } {
            109.0
        } else if { let t = x * 110.0; t > 1.0 } {
            110.0
        } else if { let t = x * 111.0; t > 1.0 } {
            111.0
        } else if { let t = x * 112.0; t > 1.0 } {
            112.0
        } else if { let t = x * 113.0; t > 1.0 } {
            113.0
        } else if { let t = x * 114.0; t > 1.0 } {
            114.0
        } else if { let t = x * 115.0; t > 1.0 } {
            115.0
        } else if { let t = x * 116.0; t > 1.0 } {
            116.0
        } else if { let t = x * 117.0; t > 1.0 } {
            117.0
        } else if { let t = x * 118.0; t > 1.0 } {
            118.0
        } else if { let t = x * 119.0; t > 1.0 } {
            119.0
        } else if { let t = x * 120.0; t > 1.0 } {
            120.0
        } else if { let t = x * 121.0; t > 1.0 } {
            121.0
        } else if { let t = x * 122.0; t > 1.0 } {
            122.0
        } else if { let t = x * 123.0; t > 1.0 } {
            123.0
        } else if { let t = x * 124.0; t > 1.0 } {
            124.0
        } else if { let t = x * 125.0; t > 1.0 } {
            125.0
        } else if { let t = x * 126.0; t > 1.0 } {
            126.0
        } else if { let t = x * 127.0; t > 1.0 } {
            127.0
        } else if { let t = x * 128.0; t > 1.0 } {
            128.0
        } else if { let t = x * 129.0; t > 1.0 } {
            129.0
        } else {
            0.0
        }
    }
}

fn main() {}
