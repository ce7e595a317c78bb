//! The `droplet` binary: the command line of [`droplet::cli`], with the counting allocator
//! that `droplet bench` reads its heap per particle from.

use std::process::ExitCode;

#[global_allocator]
static HEAP: droplet::bench::heap::CountingAllocator = droplet::bench::heap::CountingAllocator;

fn main() -> ExitCode {
    droplet::cli::main()
}
