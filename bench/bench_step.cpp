// placeholder-free minimal build target, replaced below
int main() { return 0; }
