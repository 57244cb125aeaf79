fn main() {
    std::process::exit(granular_app::cli::main());
}
