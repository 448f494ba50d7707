/* QEMU mps2-an386: Cortex-M4F, thumbv7em-none-eabihf. 4 MiB flash, 4 MiB RAM. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
