;; pano4d's per-frame output layer in WebAssembly SIMD (compiled by wabt's wat2wasm in build.sh).
;;
;; Once the hidden layers have run (p4d.js), each frame of the stream is, per vertex i and
;; coordinate c, one dot product: out[3i + c] = bias_c + <h_c(i), w_c> + <C(i), l_c>.  Scalar
;; JavaScript does about 0.5 G multiply-adds a second here (4.5 ms a frame for 14k vertices,
;; bench/viewer.py); four lanes at a time, with the code C(i) read once for the three
;; coordinates, it is several times faster.  No library offers a 100-byte kernel like this one
;; (TensorFlow.js' WebAssembly backend would add ~0.5 MB to a page whose budget is 1.5 MB).
;;
;; feats: V rows of S = 3 hp + kp floats, [h_x | h_y | h_z | C], every block a multiple of 4 floats
;; wts:   [w_x (hp) | w_y (hp) | w_z (hp) | l_x (kp) | l_y (kp) | l_z (kp)]
;; out:   V rows of 3 floats
(module
  (memory (export "memory") 1)
  (func (export "frame") (param $feats i32) (param $v i32) (param $hp i32) (param $kp i32)
        (param $wts i32) (param $bx f32) (param $by f32) (param $bz f32) (param $out i32)
    (local $i i32) (local $p i32) (local $j i32) (local $hb i32) (local $kb i32) (local $stride i32)
    (local $ax v128) (local $ay v128) (local $az v128) (local $c v128)
    (local $py i32) (local $pz i32) (local $pc i32)
    (local $wy i32) (local $wz i32) (local $lx i32) (local $ly i32) (local $lz i32)
    (local.set $hb (i32.shl (local.get $hp) (i32.const 2)))
    (local.set $kb (i32.shl (local.get $kp) (i32.const 2)))
    (local.set $stride (i32.add (i32.mul (local.get $hb) (i32.const 3)) (local.get $kb)))
    (local.set $wy (i32.add (local.get $wts) (local.get $hb)))
    (local.set $wz (i32.add (local.get $wy) (local.get $hb)))
    (local.set $lx (i32.add (local.get $wz) (local.get $hb)))
    (local.set $ly (i32.add (local.get $lx) (local.get $kb)))
    (local.set $lz (i32.add (local.get $ly) (local.get $kb)))
    (local.set $p (local.get $feats))
    (block $done
      (loop $rows
        (br_if $done (i32.ge_u (local.get $i) (local.get $v)))
        (local.set $ax (v128.const f32x4 0 0 0 0))
        (local.set $ay (v128.const f32x4 0 0 0 0))
        (local.set $az (v128.const f32x4 0 0 0 0))
        (local.set $py (i32.add (local.get $p) (local.get $hb)))
        (local.set $pz (i32.add (local.get $py) (local.get $hb)))
        (local.set $pc (i32.add (local.get $pz) (local.get $hb)))
        ;; the hidden states, one block per coordinate
        (local.set $j (i32.const 0))
        (block $hd
          (loop $hl
            (br_if $hd (i32.ge_u (local.get $j) (local.get $hb)))
            (local.set $ax (f32x4.add (local.get $ax)
              (f32x4.mul (v128.load (i32.add (local.get $p) (local.get $j)))
                         (v128.load (i32.add (local.get $wts) (local.get $j))))))
            (local.set $ay (f32x4.add (local.get $ay)
              (f32x4.mul (v128.load (i32.add (local.get $py) (local.get $j)))
                         (v128.load (i32.add (local.get $wy) (local.get $j))))))
            (local.set $az (f32x4.add (local.get $az)
              (f32x4.mul (v128.load (i32.add (local.get $pz) (local.get $j)))
                         (v128.load (i32.add (local.get $wz) (local.get $j))))))
            (local.set $j (i32.add (local.get $j) (i32.const 16)))
            (br $hl)))
        ;; the code, read once for the three linear paths
        (local.set $j (i32.const 0))
        (block $kd
          (loop $kl
            (br_if $kd (i32.ge_u (local.get $j) (local.get $kb)))
            (local.set $c (v128.load (i32.add (local.get $pc) (local.get $j))))
            (local.set $ax (f32x4.add (local.get $ax)
              (f32x4.mul (local.get $c) (v128.load (i32.add (local.get $lx) (local.get $j))))))
            (local.set $ay (f32x4.add (local.get $ay)
              (f32x4.mul (local.get $c) (v128.load (i32.add (local.get $ly) (local.get $j))))))
            (local.set $az (f32x4.add (local.get $az)
              (f32x4.mul (local.get $c) (v128.load (i32.add (local.get $lz) (local.get $j))))))
            (local.set $j (i32.add (local.get $j) (i32.const 16)))
            (br $kl)))
        (f32.store (local.get $out) (f32.add (local.get $bx)
          (f32.add (f32.add (f32x4.extract_lane 0 (local.get $ax)) (f32x4.extract_lane 1 (local.get $ax)))
                   (f32.add (f32x4.extract_lane 2 (local.get $ax)) (f32x4.extract_lane 3 (local.get $ax))))))
        (f32.store offset=4 (local.get $out) (f32.add (local.get $by)
          (f32.add (f32.add (f32x4.extract_lane 0 (local.get $ay)) (f32x4.extract_lane 1 (local.get $ay)))
                   (f32.add (f32x4.extract_lane 2 (local.get $ay)) (f32x4.extract_lane 3 (local.get $ay))))))
        (f32.store offset=8 (local.get $out) (f32.add (local.get $bz)
          (f32.add (f32.add (f32x4.extract_lane 0 (local.get $az)) (f32x4.extract_lane 1 (local.get $az)))
                   (f32.add (f32x4.extract_lane 2 (local.get $az)) (f32x4.extract_lane 3 (local.get $az))))))
        (local.set $out (i32.add (local.get $out) (i32.const 12)))
        (local.set $p (i32.add (local.get $p) (local.get $stride)))
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (br $rows))))
;; out[i, :] = relu(b + in[i, :n_in] W), every row of out n_out floats (a multiple of 4), W row-major
;; (n_in, n_out), rows of in and out ``in_stride`` and ``out_stride`` bytes apart: the decoder's two
;; hidden layers, once for every vertex (four output lanes at a time).
  (func (export "dense") (param $in i32) (param $v i32) (param $n_in i32) (param $in_stride i32)
        (param $w i32) (param $b i32) (param $n_out i32) (param $out i32) (param $out_stride i32)
    (local $i i32) (local $jb i32) (local $ob i32) (local $c i32) (local $acc v128) (local $wp i32) (local $ip i32)
    (local $row i32)
    (local.set $ob (i32.shl (local.get $n_out) (i32.const 2)))
    (block $done
      (loop $rows
        (br_if $done (i32.ge_u (local.get $i) (local.get $v)))
        (local.set $jb (i32.const 0))
        (block $jd
          (loop $jl
            (br_if $jd (i32.ge_u (local.get $jb) (local.get $ob)))
            (local.set $acc (v128.load (i32.add (local.get $b) (local.get $jb))))
            (local.set $wp (i32.add (local.get $w) (local.get $jb)))
            (local.set $ip (local.get $in))
            (local.set $c (i32.const 0))
            (block $cd
              (loop $cl
                (br_if $cd (i32.ge_u (local.get $c) (local.get $n_in)))
                (local.set $acc (f32x4.add (local.get $acc)
                  (f32x4.mul (f32x4.splat (f32.load (local.get $ip))) (v128.load (local.get $wp)))))
                (local.set $ip (i32.add (local.get $ip) (i32.const 4)))
                (local.set $wp (i32.add (local.get $wp) (local.get $ob)))
                (local.set $c (i32.add (local.get $c) (i32.const 1)))
                (br $cl)))
            (v128.store (i32.add (local.get $out) (local.get $jb))
              (f32x4.max (local.get $acc) (v128.const f32x4 0 0 0 0)))
            (local.set $jb (i32.add (local.get $jb) (i32.const 16)))
            (br $jl)))
        (local.set $in (i32.add (local.get $in) (local.get $in_stride)))
        (local.set $out (i32.add (local.get $out) (local.get $out_stride)))
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (br $rows))))
)
