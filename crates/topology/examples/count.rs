use linksyn_topology::*;
fn main() {
    let args: Vec<usize> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    let (dof, n) = (args[0] as u32, args[1]);
    let t = std::time::Instant::now();
    let c = chains(ChainSpec::new(dof, n)).unwrap();
    let t1 = t.elapsed();
    let m = mechanisms(&c, JointTyping::RevoluteOnly);
    println!("dof {dof} n {n}: chains {} ({:?}), mechanisms {} ({:?})", c.len(), t1, m.len(), t.elapsed());
}
