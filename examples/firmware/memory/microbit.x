/* QEMU microbit: nRF51822, Cortex-M0, thumbv6m-none-eabi. 256 KiB flash, 16 KiB RAM. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 256K
  RAM   : ORIGIN = 0x20000000, LENGTH = 16K
}
