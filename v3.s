	.file	"<string>"
	.section	.ltext,"axl",@progbits
	.globl	_ZN3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE
	.p2align	4
	.type	_ZN3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE,@function
_ZN3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE:
	pushq	%r15
	pushq	%r14
	pushq	%r12
	pushq	%rbx
	subq	$128, %rsp
	movq	464(%rsp), %rax
	movq	296(%rsp), %r15
	movq	256(%rsp), %rdx
	movq	%r15, %rbx
	sarq	$63, %rbx
	movq	264(%rsp), %rsi
	andq	%rbx, %rsi
	addq	%r15, %rsi
	imulq	272(%rsp), %rsi
	vmovsd	(%rdx,%rsi,8), %xmm4
	vmovsd	8(%rdx,%rsi,8), %xmm5
	vmovsd	16(%rdx,%rsi,8), %xmm6
	vmovsd	24(%rdx,%rsi,8), %xmm7
	vmovsd	32(%rdx,%rsi,8), %xmm8
	vmovsd	40(%rdx,%rsi,8), %xmm9
	vmovsd	48(%rdx,%rsi,8), %xmm10
	vmovsd	56(%rdx,%rsi,8), %xmm11
	vmovsd	64(%rdx,%rsi,8), %xmm12
	vmovsd	72(%rdx,%rsi,8), %xmm13
	vmovsd	80(%rdx,%rsi,8), %xmm14
	vmovsd	88(%rdx,%rsi,8), %xmm15
	vmovsd	96(%rdx,%rsi,8), %xmm16
	vmovsd	104(%rdx,%rsi,8), %xmm17
	vmovsd	112(%rdx,%rsi,8), %xmm18
	vmovsd	120(%rdx,%rsi,8), %xmm19
	vmovsd	128(%rdx,%rsi,8), %xmm20
	vmovsd	136(%rdx,%rsi,8), %xmm21
	vmovsd	144(%rdx,%rsi,8), %xmm22
	vmovsd	152(%rdx,%rsi,8), %xmm23
	vmovsd	160(%rdx,%rsi,8), %xmm24
	vmovsd	168(%rdx,%rsi,8), %xmm25
	vmovsd	176(%rdx,%rsi,8), %xmm26
	vmovsd	184(%rdx,%rsi,8), %xmm27
	vmovsd	192(%rdx,%rsi,8), %xmm28
	vmovsd	200(%rdx,%rsi,8), %xmm29
	vmovsd	208(%rdx,%rsi,8), %xmm30
	vmovsd	216(%rdx,%rsi,8), %xmm31
	vmovsd	224(%rdx,%rsi,8), %xmm0
	vmovsd	232(%rdx,%rsi,8), %xmm1
	vmovsd	240(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 40(%rsp)
	vmovsd	248(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 32(%rsp)
	vmovsd	256(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 24(%rsp)
	vmovsd	264(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 16(%rsp)
	vmovsd	272(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 8(%rsp)
	vmovsd	280(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, -120(%rsp)
	vmovsd	288(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, -128(%rsp)
	vmovsd	296(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 120(%rsp)
	vmovsd	304(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 112(%rsp)
	vmovsd	312(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 104(%rsp)
	vmovsd	320(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 96(%rsp)
	vmovsd	328(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 88(%rsp)
	vmovsd	336(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 80(%rsp)
	vmovsd	344(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 72(%rsp)
	vmovsd	352(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 64(%rsp)
	vmovsd	360(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 56(%rsp)
	vmovsd	368(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, 48(%rsp)
	vmovsd	376(%rdx,%rsi,8), %xmm2
	vmovsd	%xmm2, (%rsp)
	movq	424(%rsp), %rcx
	vmovsd	384(%rdx,%rsi,8), %xmm2
	vmovsd	392(%rdx,%rsi,8), %xmm3
	testq	%rcx, %rcx
	vmovsd	%xmm2, -8(%rsp)
	vmovsd	%xmm15, -16(%rsp)
	vmovsd	%xmm16, -24(%rsp)
	vmovsd	%xmm13, -32(%rsp)
	vmovsd	%xmm14, -40(%rsp)
	vmovsd	%xmm11, -48(%rsp)
	vmovsd	%xmm12, -56(%rsp)
	vmovsd	%xmm9, -64(%rsp)
	vmovsd	%xmm10, -72(%rsp)
	vmovsd	%xmm7, -80(%rsp)
	vmovsd	%xmm8, -88(%rsp)
	vmovsd	%xmm5, -96(%rsp)
	vmovsd	%xmm6, -104(%rsp)
	vmovsd	%xmm4, -112(%rsp)
	jle	.LBB0_1
	movq	416(%rsp), %r14
	movq	400(%rsp), %rdx
	movq	392(%rsp), %rsi
	movq	344(%rsp), %r8
	movq	336(%rsp), %r9
	movq	192(%rsp), %r10
	movq	184(%rsp), %r11
	andq	176(%rsp), %rbx
	movq	168(%rsp), %r12
	addq	%r15, %rbx
	movq	%r10, %r15
	imulq	%r11, %r15
	imulq	%rbx, %r15
	leaq	(%r12,%r15,8), %rbx
	incq	%rcx
	vmovapd	%xmm17, %xmm6
	vmovapd	%xmm18, %xmm4
	vmovapd	%xmm19, %xmm8
	vmovapd	%xmm20, %xmm7
	vmovapd	%xmm21, %xmm11
	vmovapd	%xmm22, %xmm10
	vmovapd	%xmm23, %xmm14
	vmovapd	%xmm24, %xmm13
	vmovapd	%xmm25, %xmm16
	vmovapd	%xmm26, %xmm15
	vmovapd	%xmm27, %xmm19
	vmovapd	%xmm28, %xmm18
	vmovapd	%xmm29, %xmm22
	vmovapd	%xmm30, %xmm21
	vmovapd	%xmm31, %xmm25
	vmovapd	%xmm0, %xmm24
	vmovapd	%xmm1, %xmm27
	vmovsd	-120(%rsp), %xmm5
	vmovsd	-128(%rsp), %xmm9
	vmovsd	120(%rsp), %xmm12
	vmovsd	112(%rsp), %xmm17
	vmovsd	104(%rsp), %xmm20
	vmovsd	96(%rsp), %xmm23
	vmovsd	88(%rsp), %xmm26
	vmovsd	80(%rsp), %xmm28
	vmovsd	72(%rsp), %xmm29
	vmovsd	64(%rsp), %xmm30
	vmovsd	56(%rsp), %xmm31
	vmovsd	48(%rsp), %xmm0
	.p2align	4
.LBB0_3:
	vmovsd	%xmm3, -120(%rsp)
	movq	%r14, %r15
	sarq	$63, %r15
	movq	%r15, %r12
	andq	%r8, %r12
	leaq	(%r9,%r12,8), %r12
	movq	(%r12,%r14,8), %r12
	andq	%rdx, %r15
	leaq	(%rsi,%r15,8), %r15
	vmovsd	(%r15,%r14,8), %xmm2
	movq	%r12, %r15
	sarq	$63, %r15
	andq	%r11, %r15
	addq	%r12, %r15
	imulq	%r10, %r15
	vmulsd	(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-112(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -112(%rsp)
	vmulsd	8(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-96(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -96(%rsp)
	vmulsd	16(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-104(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -104(%rsp)
	vmulsd	24(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-80(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -80(%rsp)
	vmulsd	32(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-88(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -88(%rsp)
	vmulsd	40(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-64(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -64(%rsp)
	vmulsd	48(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-72(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -72(%rsp)
	vmulsd	56(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-48(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -48(%rsp)
	vmulsd	64(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-56(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -56(%rsp)
	vmulsd	72(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-32(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -32(%rsp)
	vmulsd	80(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-40(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -40(%rsp)
	vmulsd	88(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-16(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -16(%rsp)
	vmulsd	96(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	-24(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -24(%rsp)
	vmulsd	104(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm6, %xmm6
	vmulsd	112(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm4, %xmm4
	vmovsd	%xmm4, -128(%rsp)
	vmulsd	120(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm8, %xmm8
	vmulsd	128(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm7, %xmm7
	vmulsd	136(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm11, %xmm11
	vmulsd	144(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm10, %xmm10
	vmulsd	152(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm14, %xmm14
	vmulsd	160(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm13, %xmm13
	vmulsd	168(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm16, %xmm16
	vmulsd	176(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm15, %xmm15
	vmulsd	184(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm19, %xmm19
	vmulsd	192(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm18, %xmm18
	vmulsd	200(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm22, %xmm22
	vmulsd	208(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm21, %xmm21
	vmulsd	216(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm25, %xmm25
	vmulsd	224(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm24, %xmm24
	vmulsd	232(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm27, %xmm27
	vmulsd	240(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	40(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, 40(%rsp)
	vmulsd	248(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	32(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, 32(%rsp)
	vmulsd	256(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	24(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, 24(%rsp)
	vmulsd	264(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	16(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, 16(%rsp)
	vmulsd	272(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	8(%rsp), %xmm4
	vaddsd	%xmm3, %xmm4, %xmm4
	vmovsd	%xmm4, 8(%rsp)
	vmulsd	280(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm5, %xmm5
	vmulsd	288(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm9, %xmm9
	vmulsd	296(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm12, %xmm12
	vmulsd	304(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm17, %xmm17
	vmulsd	312(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm20, %xmm20
	vmulsd	320(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm23, %xmm23
	vmulsd	328(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm26, %xmm26
	vmulsd	336(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm28, %xmm28
	vmulsd	344(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm29, %xmm29
	vmulsd	352(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm30, %xmm30
	vmulsd	360(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm31, %xmm31
	vmulsd	368(%rbx,%r15,8), %xmm2, %xmm3
	vaddsd	%xmm3, %xmm0, %xmm0
	vmulsd	376(%rbx,%r15,8), %xmm2, %xmm3
	vmovsd	(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, (%rsp)
	vmulsd	384(%rbx,%r15,8), %xmm2, %xmm3
	vmovapd	%xmm6, %xmm4
	vmovapd	%xmm5, %xmm6
	vmovapd	%xmm7, %xmm5
	vmovapd	%xmm8, %xmm7
	vmovapd	%xmm9, %xmm8
	vmovapd	%xmm10, %xmm9
	vmovapd	%xmm11, %xmm10
	vmovapd	%xmm12, %xmm11
	vmovapd	%xmm13, %xmm12
	vmovapd	%xmm14, %xmm13
	vmovapd	%xmm15, %xmm14
	vmovapd	%xmm16, %xmm15
	vmovapd	%xmm17, %xmm16
	vmovapd	%xmm18, %xmm17
	vmovapd	%xmm19, %xmm18
	vmovapd	%xmm20, %xmm19
	vmovapd	%xmm21, %xmm20
	vmovapd	%xmm22, %xmm21
	vmovapd	%xmm23, %xmm22
	vmovapd	%xmm24, %xmm23
	vmovapd	%xmm25, %xmm24
	vmovapd	%xmm26, %xmm25
	vmovapd	%xmm27, %xmm26
	vmovapd	%xmm28, %xmm27
	vmovapd	%xmm29, %xmm28
	vmovapd	%xmm30, %xmm29
	vmovsd	-8(%rsp), %xmm1
	vaddsd	%xmm3, %xmm1, %xmm1
	vmovsd	%xmm1, -8(%rsp)
	vmovapd	%xmm29, %xmm30
	vmovapd	%xmm28, %xmm29
	vmovapd	%xmm27, %xmm28
	vmovapd	%xmm26, %xmm27
	vmovapd	%xmm25, %xmm26
	vmovapd	%xmm24, %xmm25
	vmovapd	%xmm23, %xmm24
	vmovapd	%xmm22, %xmm23
	vmovapd	%xmm21, %xmm22
	vmovapd	%xmm20, %xmm21
	vmovapd	%xmm19, %xmm20
	vmovapd	%xmm18, %xmm19
	vmovapd	%xmm17, %xmm18
	vmovapd	%xmm16, %xmm17
	vmovapd	%xmm15, %xmm16
	vmovapd	%xmm14, %xmm15
	vmovapd	%xmm13, %xmm14
	vmovapd	%xmm12, %xmm13
	vmovapd	%xmm11, %xmm12
	vmovapd	%xmm10, %xmm11
	vmovapd	%xmm9, %xmm10
	vmovapd	%xmm8, %xmm9
	vmovapd	%xmm7, %xmm8
	vmovapd	%xmm5, %xmm7
	vmovapd	%xmm6, %xmm5
	vmovapd	%xmm4, %xmm6
	vmovsd	-128(%rsp), %xmm4
	vmovsd	-120(%rsp), %xmm3
	vmulsd	392(%rbx,%r15,8), %xmm2, %xmm2
	vaddsd	%xmm2, %xmm3, %xmm3
	incq	%r14
	decq	%rcx
	cmpq	$1, %rcx
	ja	.LBB0_3
	jmp	.LBB0_4
.LBB0_1:
	vmovapd	%xmm17, %xmm6
	vmovapd	%xmm18, %xmm4
	vmovapd	%xmm19, %xmm8
	vmovapd	%xmm20, %xmm7
	vmovapd	%xmm21, %xmm11
	vmovapd	%xmm22, %xmm10
	vmovapd	%xmm23, %xmm14
	vmovapd	%xmm24, %xmm13
	vmovapd	%xmm25, %xmm16
	vmovapd	%xmm26, %xmm15
	vmovapd	%xmm27, %xmm19
	vmovapd	%xmm28, %xmm18
	vmovapd	%xmm29, %xmm22
	vmovapd	%xmm30, %xmm21
	vmovapd	%xmm31, %xmm25
	vmovapd	%xmm0, %xmm24
	vmovapd	%xmm1, %xmm27
	vmovsd	-120(%rsp), %xmm5
	vmovsd	-128(%rsp), %xmm9
	vmovsd	120(%rsp), %xmm12
	vmovsd	112(%rsp), %xmm17
	vmovsd	104(%rsp), %xmm20
	vmovsd	96(%rsp), %xmm23
	vmovsd	88(%rsp), %xmm26
	vmovsd	80(%rsp), %xmm28
	vmovsd	72(%rsp), %xmm29
	vmovsd	64(%rsp), %xmm30
	vmovsd	56(%rsp), %xmm31
	vmovsd	48(%rsp), %xmm0
.LBB0_4:
	vmovsd	-112(%rsp), %xmm1
	vmovsd	%xmm1, (%rax)
	vmovsd	-96(%rsp), %xmm1
	vmovsd	%xmm1, 8(%rax)
	vmovsd	-104(%rsp), %xmm1
	vmovsd	%xmm1, 16(%rax)
	vmovsd	-80(%rsp), %xmm1
	vmovsd	%xmm1, 24(%rax)
	vmovsd	-88(%rsp), %xmm1
	vmovsd	%xmm1, 32(%rax)
	vmovsd	-64(%rsp), %xmm1
	vmovsd	%xmm1, 40(%rax)
	vmovsd	-72(%rsp), %xmm1
	vmovsd	%xmm1, 48(%rax)
	vmovsd	-48(%rsp), %xmm1
	vmovsd	%xmm1, 56(%rax)
	vmovsd	-56(%rsp), %xmm1
	vmovsd	%xmm1, 64(%rax)
	vmovsd	-32(%rsp), %xmm1
	vmovsd	%xmm1, 72(%rax)
	vmovsd	-40(%rsp), %xmm1
	vmovsd	%xmm1, 80(%rax)
	vmovsd	-16(%rsp), %xmm1
	vmovsd	%xmm1, 88(%rax)
	vmovsd	-24(%rsp), %xmm1
	vmovsd	%xmm1, 96(%rax)
	vmovsd	%xmm6, 104(%rax)
	vmovsd	%xmm4, 112(%rax)
	vmovsd	%xmm8, 120(%rax)
	vmovsd	%xmm7, 128(%rax)
	vmovsd	%xmm11, 136(%rax)
	vmovsd	%xmm10, 144(%rax)
	vmovsd	%xmm14, 152(%rax)
	vmovsd	%xmm13, 160(%rax)
	vmovsd	%xmm16, 168(%rax)
	vmovsd	%xmm15, 176(%rax)
	vmovsd	%xmm19, 184(%rax)
	vmovsd	%xmm18, 192(%rax)
	vmovsd	%xmm22, 200(%rax)
	vmovsd	%xmm21, 208(%rax)
	vmovsd	%xmm25, 216(%rax)
	vmovsd	%xmm24, 224(%rax)
	vmovsd	%xmm27, 232(%rax)
	vmovsd	40(%rsp), %xmm1
	vmovsd	%xmm1, 240(%rax)
	vmovsd	32(%rsp), %xmm1
	vmovsd	%xmm1, 248(%rax)
	vmovsd	24(%rsp), %xmm1
	vmovsd	%xmm1, 256(%rax)
	vmovsd	16(%rsp), %xmm1
	vmovsd	%xmm1, 264(%rax)
	vmovsd	8(%rsp), %xmm2
	vmovsd	%xmm2, 272(%rax)
	vmovsd	%xmm5, 280(%rax)
	vmovsd	%xmm9, 288(%rax)
	vmovsd	%xmm12, 296(%rax)
	vmovsd	%xmm17, 304(%rax)
	vmovsd	%xmm20, 312(%rax)
	vmovsd	%xmm23, 320(%rax)
	vmovsd	%xmm26, 328(%rax)
	vmovsd	%xmm28, 336(%rax)
	vmovsd	%xmm29, 344(%rax)
	vmovsd	%xmm30, 352(%rax)
	vmovsd	%xmm31, 360(%rax)
	vmovsd	%xmm0, 368(%rax)
	vmovsd	(%rsp), %xmm0
	vmovsd	%xmm0, 376(%rax)
	vmovsd	-8(%rsp), %xmm0
	vmovsd	%xmm0, 384(%rax)
	vmovsd	%xmm3, 392(%rax)
	movq	$0, (%rdi)
	xorl	%eax, %eax
	addq	$128, %rsp
	popq	%rbx
	popq	%r12
	popq	%r14
	popq	%r15
	retq
.Lfunc_end0:
	.size	_ZN3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE, .Lfunc_end0-_ZN3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE

	.globl	_ZN7cpython3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE
	.p2align	4
	.type	_ZN7cpython3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE,@function
_ZN7cpython3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	pushq	%r15
	.cfi_def_cfa_offset 24
	pushq	%r14
	.cfi_def_cfa_offset 32
	pushq	%r13
	.cfi_def_cfa_offset 40
	pushq	%r12
	.cfi_def_cfa_offset 48
	pushq	%rbx
	.cfi_def_cfa_offset 56
	subq	$536, %rsp
	.cfi_def_cfa_offset 592
	.cfi_offset %rbx, -56
	.cfi_offset %r12, -48
	.cfi_offset %r13, -40
	.cfi_offset %r14, -32
	.cfi_offset %r15, -24
	.cfi_offset %rbp, -16
	movq	%rsi, %rdi
	leaq	112(%rsp), %r10
	leaq	120(%rsp), %r11
	leaq	128(%rsp), %r14
	leaq	136(%rsp), %r15
	leaq	144(%rsp), %r12
	leaq	152(%rsp), %r13
	movabsq	$.const.v3, %rsi
	movabsq	$PyArg_UnpackTuple, %rbp
	xorl	%ebx, %ebx
	leaq	168(%rsp), %r8
	leaq	160(%rsp), %r9
	movl	$8, %edx
	movl	$8, %ecx
	xorl	%eax, %eax
	pushq	%r10
	.cfi_adjust_cfa_offset 8
	pushq	%r11
	.cfi_adjust_cfa_offset 8
	pushq	%r14
	.cfi_adjust_cfa_offset 8
	pushq	%r15
	.cfi_adjust_cfa_offset 8
	pushq	%r12
	.cfi_adjust_cfa_offset 8
	pushq	%r13
	.cfi_adjust_cfa_offset 8
	callq	*%rbp
	addq	$48, %rsp
	.cfi_adjust_cfa_offset -48
	vxorps	%xmm0, %xmm0, %xmm0
	vmovups	%ymm0, 240(%rsp)
	vmovups	%ymm0, 264(%rsp)
	vmovups	%ymm0, 176(%rsp)
	vmovups	%ymm0, 200(%rsp)
	vmovups	%ymm0, 304(%rsp)
	vmovups	%ymm0, 328(%rsp)
	testl	%eax, %eax
	je	.LBB1_36
	movabsq	$_ZN08NumbaEnv3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE, %rax
	cmpq	$0, (%rax)
	je	.LBB1_2
	movq	168(%rsp), %rdi
	vmovups	%ymm0, 448(%rsp)
	vmovups	%ymm0, 480(%rsp)
	vmovups	%ymm0, 504(%rsp)
	movabsq	$NRT_adapt_ndarray_from_python, %rbp
	leaq	448(%rsp), %rsi
	vzeroupper
	callq	*%rbp
	cmpq	$8, 472(%rsp)
	setne	%cl
	testl	%eax, %eax
	setne	%bl
	orb	%cl, %bl
	cmpb	$1, %bl
	je	.LBB1_4
	testb	%bl, %bl
	jne	.LBB1_6
.LBB1_7:
	movq	448(%rsp), %r12
	movq	480(%rsp), %r15
	movq	488(%rsp), %r14
	movq	496(%rsp), %r13
	movq	504(%rsp), %rax
	movq	%rax, 104(%rsp)
	movq	160(%rsp), %rdi
	vxorps	%xmm0, %xmm0, %xmm0
	vmovups	%ymm0, 368(%rsp)
	vmovups	%ymm0, 400(%rsp)
	movq	$0, 432(%rsp)
	leaq	368(%rsp), %rsi
	vzeroupper
	callq	*%rbp
	cmpq	$8, 392(%rsp)
	setne	%cl
	testl	%eax, %eax
	setne	%bl
	orb	%cl, %bl
	jne	.LBB1_8
	testb	%bl, %bl
	jne	.LBB1_13
.LBB1_10:
	movq	%r12, 32(%rsp)
	movq	%r13, 80(%rsp)
	movq	%r14, 88(%rsp)
	movq	368(%rsp), %r13
	movq	400(%rsp), %rax
	movq	%rax, 72(%rsp)
	movq	408(%rsp), %rax
	movq	%rax, 64(%rsp)
	movq	416(%rsp), %rax
	movq	%rax, 56(%rsp)
	movq	152(%rsp), %rdi
	movabsq	$PyNumber_Long, %rax
	callq	*%rax
	movq	%rax, %rbx
	movabsq	$PyLong_AsLongLong, %rax
	movabsq	$Py_DecRef, %r14
	testq	%rbx, %rbx
	movq	%r15, 96(%rsp)
	je	.LBB1_11
	movq	%rbx, %rdi
	movq	%rax, %r12
	callq	*%rax
	movq	%rax, 24(%rsp)
	movq	%rbx, %rdi
	callq	*%r14
	movabsq	$PyErr_Occurred, %rax
	callq	*%rax
	testq	%rax, %rax
	jne	.LBB1_12
.LBB1_16:
	movq	144(%rsp), %rdi
	vxorps	%xmm0, %xmm0, %xmm0
	vmovups	%ymm0, 240(%rsp)
	vmovups	%ymm0, 264(%rsp)
	leaq	240(%rsp), %rsi
	vzeroupper
	callq	*%rbp
	testl	%eax, %eax
	jne	.LBB1_18
	cmpq	$8, 264(%rsp)
	jne	.LBB1_18
	movq	240(%rsp), %rbx
	movq	272(%rsp), %rax
	movq	%rax, 48(%rsp)
	movq	280(%rsp), %r15
	movq	136(%rsp), %rdi
	vxorps	%xmm0, %xmm0, %xmm0
	vmovups	%ymm0, 176(%rsp)
	vmovups	%ymm0, 200(%rsp)
	leaq	176(%rsp), %rsi
	vzeroupper
	callq	*%rbp
	testl	%eax, %eax
	jne	.LBB1_21
	cmpq	$8, 200(%rsp)
	jne	.LBB1_21
	movq	%r15, 40(%rsp)
	movq	%rbx, 8(%rsp)
	movq	%r13, 16(%rsp)
	movq	176(%rsp), %rax
	movq	%rax, (%rsp)
	movq	208(%rsp), %r15
	movq	216(%rsp), %r13
	movq	128(%rsp), %rdi
	movabsq	$PyNumber_Long, %rax
	callq	*%rax
	testq	%rax, %rax
	je	.LBB1_23
	movq	%rax, %rbx
	movq	%rax, %rdi
	callq	*%r12
	movq	%rax, %rbp
	movq	%rbx, %rdi
	movq	%r14, %rbx
	callq	*%r14
	movabsq	$PyErr_Occurred, %rax
	callq	*%rax
	testq	%rax, %rax
	jne	.LBB1_24
.LBB1_28:
	movq	120(%rsp), %rdi
	movabsq	$PyNumber_Long, %rax
	callq	*%rax
	testq	%rax, %rax
	je	.LBB1_29
	movq	%rax, %r14
	movq	%rax, %rdi
	callq	*%r12
	movq	%rbx, %rcx
	movq	%rax, %rbx
	movq	%r14, %rdi
	callq	*%rcx
	movabsq	$PyErr_Occurred, %rax
	callq	*%rax
	testq	%rax, %rax
	jne	.LBB1_24
.LBB1_32:
	movq	112(%rsp), %rdi
	vxorps	%xmm0, %xmm0, %xmm0
	vmovups	%ymm0, 304(%rsp)
	vmovups	%ymm0, 328(%rsp)
	leaq	304(%rsp), %rsi
	movabsq	$NRT_adapt_ndarray_from_python, %rax
	vzeroupper
	callq	*%rax
	testl	%eax, %eax
	jne	.LBB1_34
	cmpq	$8, 328(%rsp)
	jne	.LBB1_34
	movq	304(%rsp), %r14
	movq	336(%rsp), %rax
	subq	$320, %rsp
	.cfi_adjust_cfa_offset 320
	movq	%rax, 296(%rsp)
	movq	%rbx, 256(%rsp)
	movq	%rbp, 248(%rsp)
	movq	%r13, 232(%rsp)
	movq	%r15, 224(%rsp)
	movq	360(%rsp), %rax
	movq	%rax, 176(%rsp)
	movq	368(%rsp), %rax
	movq	%rax, 168(%rsp)
	movq	344(%rsp), %rax
	movq	%rax, 128(%rsp)
	movq	376(%rsp), %rax
	movq	%rax, 104(%rsp)
	movq	384(%rsp), %rax
	movq	%rax, 96(%rsp)
	movq	392(%rsp), %rax
	movq	%rax, 88(%rsp)
	movq	424(%rsp), %rax
	movq	%rax, 24(%rsp)
	movq	400(%rsp), %rax
	movq	%rax, 16(%rsp)
	movq	408(%rsp), %rax
	movq	%rax, 8(%rsp)
	movq	416(%rsp), %rax
	movq	%rax, (%rsp)
	movabsq	$_ZN3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE, %rax
	leaq	760(%rsp), %rdi
	callq	*%rax
	addq	$320, %rsp
	.cfi_adjust_cfa_offset -320
	movabsq	$NRT_decref, %rbx
	movq	32(%rsp), %rdi
	callq	*%rbx
	movq	16(%rsp), %rdi
	callq	*%rbx
	movq	8(%rsp), %rdi
	callq	*%rbx
	movq	(%rsp), %rdi
	callq	*%rbx
	movq	%r14, %rdi
	callq	*%rbx
	movabsq	$_Py_NoneStruct, %rbx
	movabsq	$Py_IncRef, %rax
	movq	%rbx, %rdi
	callq	*%rax
.LBB1_36:
	movq	%rbx, %rax
	addq	$536, %rsp
	.cfi_def_cfa_offset 56
	popq	%rbx
	.cfi_def_cfa_offset 48
	popq	%r12
	.cfi_def_cfa_offset 40
	popq	%r13
	.cfi_def_cfa_offset 32
	popq	%r14
	.cfi_def_cfa_offset 24
	popq	%r15
	.cfi_def_cfa_offset 16
	popq	%rbp
	.cfi_def_cfa_offset 8
	vzeroupper
	retq
.LBB1_2:
	.cfi_def_cfa_offset 592
	movabsq	$PyExc_RuntimeError, %rdi
	movabsq	$".const.missing Environment: _ZN08NumbaEnv3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE", %rsi
	movabsq	$PyErr_SetString, %rax
	vzeroupper
	callq	*%rax
	xorl	%ebx, %ebx
	jmp	.LBB1_36
.LBB1_4:
	movabsq	$PyExc_TypeError, %rdi
	movabsq	$".const.can't unbox array from PyObject into native value.  The object maybe of a different type", %rsi
	movabsq	$PyErr_SetString, %rax
	callq	*%rax
	testb	%bl, %bl
	je	.LBB1_7
.LBB1_6:
	xorl	%ebx, %ebx
	jmp	.LBB1_36
.LBB1_8:
	movabsq	$PyExc_TypeError, %rdi
	movabsq	$".const.can't unbox array from PyObject into native value.  The object maybe of a different type", %rsi
	movabsq	$PyErr_SetString, %rax
	callq	*%rax
	testb	%bl, %bl
	je	.LBB1_10
	jmp	.LBB1_13
.LBB1_11:
	movq	%rax, %r12
	movq	$0, 24(%rsp)
	movabsq	$PyErr_Occurred, %rax
	callq	*%rax
	testq	%rax, %rax
	je	.LBB1_16
	jmp	.LBB1_12
.LBB1_18:
	movabsq	$PyExc_TypeError, %rdi
	movabsq	$".const.can't unbox array from PyObject into native value.  The object maybe of a different type", %rsi
	movabsq	$PyErr_SetString, %rax
	callq	*%rax
	jmp	.LBB1_12
.LBB1_21:
	movabsq	$PyExc_TypeError, %rdi
	movabsq	$".const.can't unbox array from PyObject into native value.  The object maybe of a different type", %rsi
	movabsq	$PyErr_SetString, %rax
	callq	*%rax
	jmp	.LBB1_25
.LBB1_23:
	xorl	%ebp, %ebp
	movq	%r14, %rbx
	movabsq	$PyErr_Occurred, %rax
	callq	*%rax
	testq	%rax, %rax
	je	.LBB1_28
	jmp	.LBB1_24
.LBB1_29:
	xorl	%ebx, %ebx
	movabsq	$PyErr_Occurred, %rax
	callq	*%rax
	testq	%rax, %rax
	je	.LBB1_32
	jmp	.LBB1_24
.LBB1_34:
	movabsq	$PyExc_TypeError, %rdi
	movabsq	$".const.can't unbox array from PyObject into native value.  The object maybe of a different type", %rsi
	movabsq	$PyErr_SetString, %rax
	callq	*%rax
.LBB1_24:
	movabsq	$NRT_decref, %rax
	movq	(%rsp), %rdi
	callq	*%rax
	movq	16(%rsp), %r13
	movq	8(%rsp), %rbx
.LBB1_25:
	movabsq	$NRT_decref, %rax
	movq	%rbx, %rdi
	callq	*%rax
.LBB1_12:
	movabsq	$NRT_decref, %rax
	movq	%r13, %rdi
	callq	*%rax
	movq	32(%rsp), %r12
.LBB1_13:
	movabsq	$NRT_decref, %rax
	movq	%r12, %rdi
	callq	*%rax
	xorl	%ebx, %ebx
	jmp	.LBB1_36
.Lfunc_end1:
	.size	_ZN7cpython3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE, .Lfunc_end1-_ZN7cpython3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE
	.cfi_endproc

	.globl	cfunc._ZN3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE
	.p2align	4
	.type	cfunc._ZN3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE,@function
cfunc._ZN3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE:
	subq	$328, %rsp
	vmovaps	336(%rsp), %xmm0
	vmovups	408(%rsp), %xmm1
	movq	424(%rsp), %rax
	movq	448(%rsp), %rcx
	vmovups	488(%rsp), %xmm2
	vmovaps	544(%rsp), %xmm3
	vmovups	568(%rsp), %xmm4
	movq	616(%rsp), %rdx
	movq	$0, 320(%rsp)
	movq	%rdx, 296(%rsp)
	vmovups	%xmm4, 248(%rsp)
	vmovups	%xmm3, 224(%rsp)
	vmovups	%xmm2, 168(%rsp)
	movq	%rcx, 128(%rsp)
	movq	%rax, 104(%rsp)
	vmovups	%xmm1, 88(%rsp)
	vmovups	%xmm0, 16(%rsp)
	movq	%r9, 8(%rsp)
	movq	%r8, (%rsp)
	movabsq	$_ZN3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE, %rax
	leaq	320(%rsp), %rdi
	callq	*%rax
	movq	320(%rsp), %rax
	addq	$328, %rsp
	retq
.Lfunc_end2:
	.size	cfunc._ZN3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE, .Lfunc_end2-cfunc._ZN3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE

	.weak	NRT_decref
	.p2align	4
	.type	NRT_decref,@function
NRT_decref:
	.cfi_startproc
	testq	%rdi, %rdi
	je	.LBB3_2
	#MEMBARRIER
	lock		decq	(%rdi)
	je	.LBB3_3
.LBB3_2:
	retq
.LBB3_3:
	#MEMBARRIER
	movabsq	$NRT_MemInfo_call_dtor, %rax
	jmpq	*%rax
.Lfunc_end3:
	.size	NRT_decref, .Lfunc_end3-NRT_decref
	.cfi_endproc

	.type	.const.v3,@object
	.section	.lrodata,"al",@progbits
.const.v3:
	.asciz	"v3"
	.size	.const.v3, 3

	.type	_ZN08NumbaEnv3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE,@object
	.comm	_ZN08NumbaEnv3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE,8,8
	.type	".const.missing Environment: _ZN08NumbaEnv3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE",@object
	.p2align	4, 0x0
".const.missing Environment: _ZN08NumbaEnv3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE":
	.asciz	"missing Environment: _ZN08NumbaEnv3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE"
	.size	".const.missing Environment: _ZN08NumbaEnv3hid2v3B3v24B40c8tJTIeFIjxB2IKSgI4CrvSCKg1MMfAwK4LIaQIAE5ArrayIdLi3E1C7mutable7alignedE5ArrayIdLi2E1C7mutable7alignedEx5ArrayIxLi1E1C7mutable7alignedE5ArrayIdLi1E1C7mutable7alignedExx5ArrayIdLi1E1C7mutable7alignedE", 249

	.type	".const.can't unbox array from PyObject into native value.  The object maybe of a different type",@object
	.p2align	4, 0x0
".const.can't unbox array from PyObject into native value.  The object maybe of a different type":
	.asciz	"can't unbox array from PyObject into native value.  The object maybe of a different type"
	.size	".const.can't unbox array from PyObject into native value.  The object maybe of a different type", 89

	.section	".note.GNU-stack","",@progbits
